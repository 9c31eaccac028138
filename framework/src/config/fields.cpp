#include "fields.hpp"

#include <demir/config/limits.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace demir::detail {

namespace {
std::string unit_text(const char* unit) { return (unit && *unit) ? std::string(" (") + unit + ")" : std::string(); }
}  // namespace

const char* kind_of(const Params& p) { return p.kind(); }


double positive(const Params& p, const std::string& key, double fallback, const char* unit) {
  // Read allowing any sign, so that -1 and 0 get the same message.
  const double x = p.number(key, fallback, unit, true);
  if (!(x > 0))
    p.fail(key, "'" + key + "': expected a positive number" + unit_text(unit) + ", found " + p.child(key).dump());
  return x;
}

Vec2 positive_vec2(const Params& p, const std::string& key, const Vec2& fallback) {
  const auto v = p.vec2(key);
  if (!v) return fallback;
  if (!(v->x() > 0 && v->y() > 0))
    p.fail(key, "'" + key + "': expected two positive extents [x, y] in metres, found " + p.child(key).dump());
  return *v;
}

Pose2 pose_of(const Params& p) {
  if (!p.is_map()) p.fail(std::string("expected a pose {position: [x, y], heading: rad}, found ") + kind_of(p));
  p.allow({"position", "heading"});
  Pose2 pose;
  pose.position = p.required_vec2("position");
  pose.heading = p.number("heading", 0.0, "rad", true);
  return pose;
}

std::string id_of(const Params& p, const char* what) {
  const std::string id = p.required_string("id");
  if (id.empty()) p.fail("id", std::string(what) + " id must not be empty");
  for (const unsigned char c : id)
    if (std::isspace(c) || std::iscntrl(c) || c == ',' || c == '"')
      p.fail("id", std::string(what) + " id '" + (id.size() > 64 ? id.substr(0, 60) + "..." : id) +
                       "' must not contain spaces, commas, quotes or control characters");
  if (id.size() > limits::kMaxNameBytes)
    p.fail("id", std::string(what) + " id of " + std::to_string(id.size()) + " bytes is longer than the limit of " +
                     std::to_string(limits::kMaxNameBytes) + " ('" + id.substr(0, 40) + "...')");
  return id;
}

std::vector<std::string> capability_set(const Params& p, const std::string& key) {
  std::vector<std::string> caps = p.strings(key);
  for (const auto& c : caps)
    if (c.empty()) p.fail(key, "'" + key + "': a capability name must not be empty");
    else if (c.size() > limits::kMaxNameBytes)
      p.fail(key, "'" + key + "': a capability name of " + std::to_string(c.size()) + " bytes is longer than the limit of " +
                      std::to_string(limits::kMaxNameBytes) + " ('" + c.substr(0, 40) + "...')");
  std::sort(caps.begin(), caps.end());
  caps.erase(std::unique(caps.begin(), caps.end()), caps.end());
  return caps;
}

std::vector<Params> list_of(const Params& p, const std::string& key) {
  const Params c = p.child(key);
  std::vector<Params> out;
  if (!c.node().IsDefined() || c.node().IsNull()) return out;
  if (!c.is_sequence()) c.fail("'" + key + "': expected a list, found " + kind_of(c));
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(c.at(i));
  return out;
}

std::vector<InputError> near_miss_keys(const Params& p, const std::vector<std::string>& known) {
  std::vector<InputError> errors;
  if (!p.is_map()) return errors;
  for (const auto& kv : p.node()) {
    const std::string k = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    // Stricter than nearest(): short keys of a world model ("mu") must not read as typos of "id".
    std::string near;
    std::size_t best = std::string::npos;
    for (const auto& c : known) {
      const std::size_t d = edit_distance(k, c);
      if (d < best) best = d, near = c;
    }
    if (best > (k.size() <= 4 ? 1u : 2u)) continue;
    const YAML::Mark m = kv.first.Mark();
    errors.emplace_back(SourceLocation{p.file(), m.line + 1, m.column + 1},
                        "unknown key '" + k + "'; did you mean '" + near + "'?");
  }
  return errors;
}

}  // namespace demir::detail
