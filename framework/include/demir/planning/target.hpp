#pragma once
// Where a task brings something: a zone id (`target: dock`) or a point (`target: [x, y]`).
// A point is reached within the task's tolerance; a zone when the thing is inside it.
#include <demir/config/params.hpp>
#include <demir/interfaces/world_view.hpp>
#include <demir/mission/scenario.hpp>

#include <optional>
#include <string>

namespace demir::planning {

struct Target {
  Vec2 point{Vec2::Zero()};  // the zone's centre, or the point
  std::string zone;          // "" for a point
  Vec2 zone_size{Vec2::Zero()};
  // Whether p counts as delivered: inside the zone, or within `tolerance` of the point.
  [[nodiscard]] bool reached(const Vec2& p, double tolerance) const;
};

// Reads relinfo[key]; throws InputError at the key for an unknown zone (nearest suggested), a
// malformed value, or a point outside the arena.
DEMIR_API Target read_target(const Params& relinfo, const std::string& key, const Scenario& scenario);

// Reads relinfo[key] as the id of a scenario object; with `kinds` non-empty the object's kind
// must be one of them. Throws InputError at the key (nearest id suggested) otherwise.
DEMIR_API const WorldObject& read_object(const Params& relinfo, const std::string& key, const Scenario& scenario,
                                         const std::vector<std::string>& kinds = {});

// Where a task that moves an object (deliver, push) begins and ends, as `w` sees the world: the
// object named by relinfo[object_key] where it is now, and the point of relinfo[target_key].
// nullopt in a world without space, or for an object `w` does not know (any more).
DEMIR_API std::optional<Vec2> object_start(const Params& relinfo, const std::string& object_key, const WorldView& w);
DEMIR_API std::optional<Vec2> target_end(const Params& relinfo, const std::string& target_key, const WorldView& w);

}  // namespace demir::planning
