#pragma once
// The robots of a run: what each can do and carry, and where it starts.
#include <demir/core/error.hpp>
#include <demir/core/geometry.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace demir {

struct RobotSpec {
  std::string id;
  std::vector<std::string> capabilities;  // sorted, unique; e.g. gripper, camera, push
  // The paper's curcs: consumable capacity (battery in J, fuel units...). Infinite when unset.
  double capacity{std::numeric_limits<double>::infinity()};
  double max_speed{0.075};   // m/s; Khepera II in Webots at 10 rad/s wheel speed
  double radius{0.035};      // m, footprint
  std::optional<Pose2> start;  // absent: the world model places the robot from the seed
  SourceLocation where;

  [[nodiscard]] bool has(const std::string& cap) const {
    return std::binary_search(capabilities.begin(), capabilities.end(), cap);
  }
  // reqcap ⊆ cap_j. `caps` must be sorted.
  [[nodiscard]] bool has_all(const std::vector<std::string>& caps) const {
    return std::includes(capabilities.begin(), capabilities.end(), caps.begin(), caps.end());
  }
};

struct Team {
  std::vector<RobotSpec> robots;
  [[nodiscard]] const RobotSpec* find(const std::string& id) const {
    for (const auto& r : robots)
      if (r.id == id) return &r;
    return nullptr;
  }
};

}  // namespace demir
