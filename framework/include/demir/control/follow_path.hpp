#pragma once
// Follow a polyline of waypoints, passing each within `waypoint_tolerance` and stopping at the
// last within the go-to tolerance. Steering (and obstacle avoidance) is GoToPose's.
#include <demir/control/go_to_pose.hpp>

#include <vector>

namespace demir::control {

class DEMIR_API FollowPath final : public Controller {
 public:
  explicit FollowPath(std::vector<Vec2> waypoints, GoToPoseOptions options = {}, double waypoint_tolerance = 0.05);

  RobotCommand step(const RobotState& state) override;
  [[nodiscard]] bool done() const override { return next_ >= path_.size(); }
  [[nodiscard]] std::size_t next_waypoint() const { return next_; }
  [[nodiscard]] const std::vector<Vec2>& waypoints() const { return path_; }

 private:
  std::vector<Vec2> path_;
  std::size_t next_{0};
  double waypoint_tolerance_;
  double final_tolerance_;
  GoToPose go_;
};

}  // namespace demir::control
