#include <demir/planning/target.hpp>

#include <algorithm>
#include <sstream>

namespace demir::planning {

bool Target::reached(const Vec2& p, double tolerance) const {
  if (zone.empty()) return distance(p, point) <= tolerance;
  return std::abs(p.x() - point.x()) <= zone_size.x() / 2 && std::abs(p.y() - point.y()) <= zone_size.y() / 2;
}

Target read_target(const Params& relinfo, const std::string& key, const Scenario& scenario) {
  if (!relinfo.has(key)) relinfo.fail("missing required field '" + key + "': a zone id or [x, y] in metres");
  const YAML::Node v = relinfo.node()[key];
  Target t;
  if (v.IsScalar()) {
    const std::string id = v.Scalar();
    const Zone* z = scenario.zone(id);
    if (z == nullptr) {
      std::vector<std::string> ids;
      for (const auto& zz : scenario.zones) ids.push_back(zz.id);
      const std::string near = nearest(id, ids);
      relinfo.fail(key, "'" + key + "': no zone '" + id + "' in the scenario" +
                            (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
    }
    t.point = z->center;
    t.zone = z->id;
    t.zone_size = z->size;
    return t;
  }
  if (!v.IsSequence()) relinfo.fail(key, "'" + key + "': expected a zone id or [x, y] in metres");
  t.point = relinfo.required_vec2(key);
  if (t.point.x() < 0.0 || t.point.y() < 0.0 || t.point.x() > scenario.arena.x() || t.point.y() > scenario.arena.y()) {
    std::ostringstream msg;
    msg << "'" << key << "': [" << t.point.x() << ", " << t.point.y() << "] m is outside the arena [0, "
        << scenario.arena.x() << "] x [0, " << scenario.arena.y() << "]";
    relinfo.fail(key, msg.str());
  }
  return t;
}

const WorldObject& read_object(const Params& relinfo, const std::string& key, const Scenario& scenario,
                               const std::vector<std::string>& kinds) {
  const std::string id = relinfo.required_string(key);
  const WorldObject* o = scenario.object(id);
  if (o == nullptr) {
    std::vector<std::string> ids;
    for (const auto& oo : scenario.objects) ids.push_back(oo.id);
    const std::string near = nearest(id, ids);
    relinfo.fail(key, "'" + key + "': no object '" + id + "' in the scenario" +
                          (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
  }
  if (!kinds.empty() && std::find(kinds.begin(), kinds.end(), o->kind) == kinds.end()) {
    std::string list;
    for (const auto& k : kinds) list += (list.empty() ? "" : " or ") + ("'" + k + "'");
    relinfo.fail(key, "'" + key + "': object '" + id + "' is a '" + o->kind + "', expected " + list);
  }
  return *o;
}

std::optional<Vec2> object_start(const Params& relinfo, const std::string& object_key, const WorldView& w) {
  if (!w.spatial()) return std::nullopt;
  const auto p = w.object_pose(relinfo.string(object_key, ""));
  return p ? std::optional<Vec2>(p->position) : std::nullopt;
}

std::optional<Vec2> target_end(const Params& relinfo, const std::string& target_key, const WorldView& w) {
  if (!w.spatial()) return std::nullopt;
  return read_target(relinfo, target_key, w.scenario()).point;
}

}  // namespace demir::planning
