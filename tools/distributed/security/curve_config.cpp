// Reads `distributed.curve` for the world or for one agent (docs/distributed.md, "Security").
#include "security/curve_config.hpp"

#include <demir/core/error.hpp>

#include <algorithm>

namespace demir::distributed {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kCurveKeys{"world_secret_key", "world_public_key", "robot_keys_dir", "robots"};

class Errors {
 public:
  template <class F>
  bool attempt(F&& f) {
    try {
      f();
      return true;
    } catch (const InputErrors& e) {
      list_.insert(list_.end(), e.errors().begin(), e.errors().end());
    } catch (const InputError& e) {
      list_.push_back(e);
    }
    return false;
  }
  void add(InputError e) { list_.push_back(std::move(e)); }
  void add(const std::vector<InputError>& more) { list_.insert(list_.end(), more.begin(), more.end()); }
  void throw_if_any() {
    if (!list_.empty()) throw InputErrors(std::move(list_));
  }

 private:
  std::vector<InputError> list_;
};

fs::path resolve(const Params& block, const std::string& rel) {
  const fs::path p(rel);
  if (p.is_absolute()) return p;
  return (fs::path(block.file()).parent_path() / p).lexically_normal();
}

// A required path field, as written and resolved.
fs::path path_field(const Params& block, const std::string& key) {
  const std::string rel = block.required_string(key);
  if (rel.empty()) block.fail(key, "'" + key + "': expected a file path, found an empty string");
  return resolve(block, rel);
}

// A key file named at `block.key`; its problems are reported at that value.
CurveKey key_at(const Params& block, const std::string& key, const fs::path& file) {
  try {
    return load_curve_key(file);
  } catch (const InputError& e) {
    throw InputError(block.location(key), e.message() + " (named by '" + key + "')");
  }
}

// The `curve` block, checked for shape; empty Params when CURVE is off.
Params curve_block(const Params& distributed, Errors& errs) {
  const Params c = distributed.child("curve");
  if (c.empty()) return c;
  if (!c.is_map())
    c.fail(std::string("'curve': expected a mapping {world_secret_key, world_public_key, robot_keys_dir | robots}, found ") +
           c.kind());
  errs.add(c.unknown_keys(kCurveKeys));
  if (!c.has("world_public_key")) errs.add(InputError(c.location(), "missing required field 'world_public_key'"));
  const bool dir = c.has("robot_keys_dir");
  const bool map = c.has("robots");
  if (dir && map)
    errs.add(InputError(c.location("robots"), "'robots' and 'robot_keys_dir' both given; use one of them"));
  if (!dir && !map)
    errs.add(InputError(c.location(), "missing 'robot_keys_dir' (a folder of <robot>.pub files) or 'robots' ({robot: public key file})"));
  if (map) {
    const Params r = c.child("robots");
    if (!r.is_map()) errs.add(InputError(r.location(), std::string("'robots': expected a mapping {robot id: public key file}, found ") + r.kind()));
  }
  return c;
}

// Where a mapping's key is written (Params::location gives its value's).
SourceLocation key_location(const Params& map, const std::string& key) {
  for (const auto& kv : map.node())
    if (kv.first.Scalar() == key) return {map.file(), kv.first.Mark().line + 1, kv.first.Mark().column + 1};
  return map.location();
}

std::string id_list(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

}  // namespace

std::optional<WorldCurve> read_world_curve(const Params& distributed, const std::vector<std::string>& team) {
  Errors errs;
  Params c;
  if (!errs.attempt([&] { c = curve_block(distributed, errs); })) errs.throw_if_any();
  if (c.empty()) return std::nullopt;
  WorldCurve out;
  bool have_secret = false;
  bool have_public = false;
  if (!c.has("world_secret_key"))
    errs.add(InputError(c.location(), "missing required field 'world_secret_key' (the world's secret key file)"));
  else
    have_secret = errs.attempt([&] { out.world.secret_key = key_at(c, "world_secret_key", path_field(c, "world_secret_key")); });
  if (c.has("world_public_key"))
    have_public = errs.attempt([&] { out.world.public_key = key_at(c, "world_public_key", path_field(c, "world_public_key")); });
  if (have_secret && have_public && curve_available() && public_of(out.world.secret_key) != out.world.public_key)
    errs.add(InputError(c.location("world_public_key"),
                        "'world_public_key' is not the public half of 'world_secret_key' (regenerate the pair with `demir keys generate`)"));

  // Which robot's key is where, and the config value a problem is reported at.
  if (c.has("robot_keys_dir") && !c.has("robots")) {
    errs.attempt([&] {
      const fs::path dir = path_field(c, "robot_keys_dir");
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) c.fail("robot_keys_dir", "'robot_keys_dir': folder " + dir.string() + " not found");
      for (const auto& id : team)
        errs.attempt([&] {
          try {
            out.robots[id] = load_curve_key(dir / (id + ".pub"));
          } catch (const InputError& e) {
            throw InputError(c.location("robot_keys_dir"), e.message() + " (robot '" + id + "', from 'robot_keys_dir')");
          }
        });
    });
  } else if (c.has("robots") && !c.has("robot_keys_dir")) {
    const Params r = c.child("robots");
    if (r.is_map()) {
      for (const auto& id : r.keys()) {
        if (std::find(team.begin(), team.end(), id) == team.end()) {
          std::string msg = "'robots': '" + id + "' is not a robot of the team";
          const std::string near = nearest(id, team);
          msg += near.empty() ? " (" + id_list(team) + ")" : "; did you mean '" + near + "'?";
          errs.add(InputError(key_location(r, id), msg));
          continue;
        }
        errs.attempt([&] { out.robots[id] = key_at(r, id, path_field(r, id)); });
      }
      std::vector<std::string> missing;
      for (const auto& id : team)
        if (!r.has(id)) missing.push_back(id);
      if (!missing.empty())
        errs.add(InputError(r.location(), "'robots': no public key for " + id_list(missing) +
                                              " (every robot of the team needs one to join)"));
    }
  }
  // A shared key would make the robot a message comes from ambiguous.
  std::map<std::string, std::string> owner{{out.world.public_key.binary(), "the world"}};
  if (!have_public) owner.clear();
  for (const auto& [id, key] : out.robots) {
    const auto [it, fresh] = owner.emplace(key.binary(), "robot '" + id + "'");
    if (!fresh)
      errs.add(InputError(c.location(c.has("robots") ? "robots" : "robot_keys_dir"),
                          "robot '" + id + "' has the same public key as " + it->second + "; every principal needs its own pair"));
  }
  errs.throw_if_any();
  return out;
}

std::optional<fs::path> default_agent_key_file(const Params& distributed, const std::string& robot) {
  Errors errs;
  Params c;
  if (!errs.attempt([&] { c = curve_block(distributed, errs); })) errs.throw_if_any();
  if (c.empty()) return std::nullopt;
  errs.throw_if_any();
  if (c.has("robot_keys_dir")) return path_field(c, "robot_keys_dir") / (robot + ".key");
  const Params r = c.child("robots");
  if (!r.has(robot))
    r.fail("'robots': no entry for robot '" + robot + "', so its secret key file is unknown (give it with --key)");
  return path_field(r, robot).replace_extension(".key");
}

std::optional<AgentCurve> read_agent_curve(const Params& distributed, const std::string& robot,
                                           const std::optional<fs::path>& key_file) {
  Errors errs;
  Params c;
  if (!errs.attempt([&] { c = curve_block(distributed, errs); })) errs.throw_if_any();
  if (c.empty()) return std::nullopt;
  errs.throw_if_any();  // the shape first: the default key path depends on it
  AgentCurve out;
  if (c.has("world_public_key"))
    errs.attempt([&] { out.world_public = key_at(c, "world_public_key", path_field(c, "world_public_key")); });
  errs.attempt([&] {
    if (key_file) {
      out.own.secret_key = load_curve_key(*key_file);
    } else {
      const auto file = default_agent_key_file(distributed, robot);
      try {
        out.own.secret_key = load_curve_key(*file);
      } catch (const InputError& e) {
        throw InputError(e.message() + " (robot '" + robot + "''s default secret key; give another with --key)");
      }
    }
    out.own.public_key = public_of(out.own.secret_key);
  });
  errs.throw_if_any();
  return out;
}

}  // namespace demir::distributed
