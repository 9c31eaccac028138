// Reads a mission file (docs/config.md, "Mission file") into a Mission, collecting every error.
#include "error_list.hpp"
#include "fields.hpp"

#include <demir/config/limits.hpp>
#include <demir/config/run_config.hpp>

#include <filesystem>
#include <map>
#include <sstream>

namespace demir {

namespace {

using detail::ErrorList;

bool inside(const Vec2& arena, const Vec2& p) { return p.x() >= 0 && p.y() >= 0 && p.x() <= arena.x() && p.y() <= arena.y(); }

std::string point(const Vec2& p) {
  std::ostringstream ss;
  ss << "[" << p.x() << ", " << p.y() << "]";
  return ss.str();
}

void check_inside(const Scenario& s, const Vec2& p, const SourceLocation& where, const std::string& what,
                  ErrorList& errs) {
  if (!inside(s.arena, p))
    errs.add(InputError(where, what + " at " + point(p) + " is outside the arena (from [0, 0] to " + point(s.arena) + " m)"));
}

void read_arena(const Params& a, Scenario& s, ErrorList& errs) {
  if (!a.node().IsDefined() || a.node().IsNull()) return;
  if (!a.is_map()) {
    errs.add(InputError(a.location(), std::string("'arena': expected a mapping, found ") + detail::kind_of(a)));
    return;
  }
  errs.add(a.unknown_keys({"size", "walls", "obstacles"}));
  errs.attempt([&] { s.arena = detail::positive_vec2(a, "size", s.arena); });
  errs.attempt([&] { s.walls = a.boolean("walls", s.walls); });
  errs.attempt([&] {
    for (const Params& o : detail::list_of(a, "obstacles")) {
      errs.attempt([&] {
        if (!o.is_map()) o.fail(std::string("obstacle: expected a mapping {center, size, heading}, found ") + detail::kind_of(o));
        errs.add(o.unknown_keys({"center", "size", "heading"}));
        Obstacle ob;
        ob.center = o.required_vec2("center");
        ob.size = detail::positive_vec2(o, "size", Vec2{0, 0});
        if (!o.has("size")) o.fail("missing required field 'size': expected [x, y] in metres");
        ob.heading = o.number("heading", 0.0, "rad", true);
        s.obstacles.push_back(ob);
        check_inside(s, ob.center, o.location("center"), "obstacle centre", errs);
      });
    }
  });
}

const std::vector<std::string> kObjectKeys{"id", "kind", "pose", "size", "mass", "friction"};

void read_objects(const Params& root, Scenario& s, ErrorList& errs) {
  std::map<std::string, SourceLocation> seen;
  errs.attempt([&] {
    for (const Params& o : detail::list_of(root, "objects")) {
      errs.attempt([&] {
        if (!o.is_map()) o.fail(std::string("object: expected a mapping {id, kind, pose, ...}, found ") + detail::kind_of(o));
        // Other keys belong to the world model (WorldObject::extra); only likely typos are refused.
        errs.add(detail::near_miss_keys(o, kObjectKeys));
        WorldObject w;
        w.where = o.location();
        w.extra = o;
        w.id = detail::id_of(o, "object");
        const auto [it, fresh] = seen.emplace(w.id, o.location("id"));
        if (!fresh) o.fail("id", "duplicate object id '" + w.id + "' (first declared at " + it->second.str() + ")");
        errs.attempt([&] { w.kind = o.string("kind", w.kind.empty() ? "item" : w.kind); });
        errs.attempt([&] {
          if (o.has("pose")) {
            w.pose = detail::pose_of(o.child("pose"));
            check_inside(s, w.pose->position, o.child("pose").location("position"), "object '" + w.id + "'", errs);
          }
        });
        errs.attempt([&] { w.size = detail::positive_vec2(o, "size", w.size); });
        errs.attempt([&] { w.mass = detail::positive(o, "mass", w.mass, "kg"); });
        errs.attempt([&] { w.friction = o.number("friction", w.friction); });
        s.objects.push_back(std::move(w));
      });
    }
  });
}

void read_zones(const Params& root, Scenario& s, ErrorList& errs) {
  std::map<std::string, SourceLocation> seen;
  errs.attempt([&] {
    for (const Params& z : detail::list_of(root, "zones")) {
      errs.attempt([&] {
        if (!z.is_map()) z.fail(std::string("zone: expected a mapping {id, center, size}, found ") + detail::kind_of(z));
        errs.add(z.unknown_keys({"id", "center", "size"}));
        Zone zone;
        zone.where = z.location();
        zone.id = detail::id_of(z, "zone");
        const auto [it, fresh] = seen.emplace(zone.id, z.location("id"));
        if (!fresh) z.fail("id", "duplicate zone id '" + zone.id + "' (first declared at " + it->second.str() + ")");
        errs.attempt([&] {
          zone.center = z.required_vec2("center");
          check_inside(s, zone.center, z.location("center"), "zone '" + zone.id + "'", errs);
        });
        errs.attempt([&] { zone.size = detail::positive_vec2(z, "size", zone.size); });
        s.zones.push_back(std::move(zone));
      });
    }
  });
}

// Guards against an int overflow in reqno() and absurd inputs; no team is this large.
constexpr long kMaxRobotsPerSlot = 100000;

int robot_count(const Params& p, const std::string& key, const char* what) {
  const long n = p.integer(key, 1);
  if (n < 1) p.fail(key, std::string(what) + " must be at least 1, found " + std::to_string(n));
  if (n > kMaxRobotsPerSlot)
    p.fail(key, std::string(what) + " " + std::to_string(n) + " is more than " + std::to_string(kMaxRobotsPerSlot));
  return static_cast<int>(n);
}

void read_slots(const Params& t, Task& task, ErrorList& errs) {
  const bool paper_form = t.has("reqcap") || t.has("reqno");
  if (t.has("slots") && paper_form) {
    errs.add(InputError(t.location("slots"), "task '" + task.id +
                                                 "': write either 'reqcap' + 'reqno' (one slot) or 'slots' (several), not both"));
    return;
  }
  if (!t.has("slots")) {
    Slot slot;
    slot.where = t.has("reqno") ? t.location("reqno") : t.has("reqcap") ? t.location("reqcap") : t.location();
    errs.attempt([&] { slot.capabilities = detail::capability_set(t, "reqcap"); });
    errs.attempt([&] { slot.count = robot_count(t, "reqno", "reqno"); });
    task.slots.push_back(std::move(slot));
    return;
  }
  const std::vector<Params> slots = detail::list_of(t, "slots");
  if (slots.empty()) errs.add(InputError(t.location("slots"), "task '" + task.id + "': 'slots' must list at least one slot"));
  for (const Params& s : slots) {
    errs.attempt([&] {
      if (!s.is_map()) s.fail(std::string("slot: expected a mapping {capabilities, count}, found ") + detail::kind_of(s));
      errs.add(s.unknown_keys({"capabilities", "count"}));
      Slot slot;
      slot.where = s.location();
      errs.attempt([&] { slot.capabilities = detail::capability_set(s, "capabilities"); });
      errs.attempt([&] { slot.count = robot_count(s, "count", "slot count"); });
      task.slots.push_back(std::move(slot));
    });
  }
}

void read_tasks(const Params& root, Mission& m, ErrorList& errs) {
  std::vector<Params> tasks;
  if (!errs.attempt([&] { tasks = detail::list_of(root, "tasks"); })) return;
  if (tasks.empty()) {
    errs.add(InputError(root.has("tasks") ? root.location("tasks") : root.location(),
                        "a mission needs at least one task under 'tasks'"));
    return;
  }
  if (tasks.size() > limits::kMaxTasks) {
    errs.add(InputError(root.location("tasks"), "a mission of " + std::to_string(tasks.size()) +
                                                     " tasks is over the limit of " + std::to_string(limits::kMaxTasks)));
    return;
  }
  for (const Params& t : tasks) {
    errs.attempt([&] {
      if (!t.is_map()) t.fail(std::string("task: expected a mapping {id, type, reqcap, reqno, deps, relinfo}, found ") + detail::kind_of(t));
      errs.add(t.unknown_keys({"id", "type", "reqcap", "reqno", "slots", "deps", "relinfo", "reqcs"}));
      Task task;
      task.where = t.location();
      task.id = detail::id_of(t, "task");
      // The task is kept even when a field is wrong, so that its dependants do not also report it unknown.
      errs.attempt([&] {
        task.type = t.required_string("type");
        task.type_where = t.location("type");
      });
      read_slots(t, task, errs);
      errs.attempt([&] { task.deps = t.strings("deps"); });
      errs.attempt([&] {
        task.relinfo = t.child("relinfo");
        if (!task.relinfo.empty() && !task.relinfo.is_map())
          task.relinfo.fail(std::string("'relinfo': expected a mapping, found ") + detail::kind_of(task.relinfo));
      });
      errs.attempt([&] { task.reqcs = t.number("reqcs", 0.0, "capacity units"); });
      m.add(std::move(task));
    });
  }
}

}  // namespace

Mission parse_mission(const Params& root) {
  ErrorList errs;
  Mission m;
  m.source_file = root.file();
  m.name = std::filesystem::path(root.file()).stem().string();
  errs.add(root.unknown_keys({"mission", "arena", "objects", "zones", "tasks"}));
  errs.attempt([&] {
    const Params head = root.child("mission");
    if (head.empty()) return;
    if (!head.is_map()) head.fail(std::string("'mission': expected a mapping {name, description}, found ") + detail::kind_of(head));
    errs.add(head.unknown_keys({"name", "description"}));
    errs.attempt([&] { m.name = head.string("name", m.name); });
    errs.attempt([&] { m.description = head.string("description", ""); });
  });
  read_arena(root.child("arena"), m.scenario, errs);
  read_objects(root, m.scenario, errs);
  read_zones(root, m.scenario, errs);
  read_tasks(root, m, errs);
  errs.attempt([&] { m.index(); });
  errs.throw_if_any();
  return m;
}

Mission load_mission(const std::string& path) { return parse_mission(Params(load_yaml_file(path), path)); }

InputKind detect_input_kind(const YAML::Node& root) {
  if (!root.IsMap()) return InputKind::mission;
  if (root["team"].IsDefined()) return InputKind::run_config;
  const YAML::Node m = root["mission"];
  if (m.IsDefined() && m.IsScalar()) return InputKind::run_config;
  // An inline mission (a run config, even one that lacks its team) has what a mission file has
  // at its top level; a mission file's own `mission:` is its {name, description} head.
  if (m.IsDefined() && m.IsMap())
    for (const char* key : {"tasks", "arena", "objects", "zones"})
      if (m[key].IsDefined()) return InputKind::run_config;
  return InputKind::mission;
}

}  // namespace demir
