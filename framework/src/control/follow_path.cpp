#include <demir/control/follow_path.hpp>

namespace demir::control {

FollowPath::FollowPath(std::vector<Vec2> waypoints, GoToPoseOptions options, double waypoint_tolerance)
    : path_(std::move(waypoints)), waypoint_tolerance_(waypoint_tolerance), final_tolerance_(options.tolerance),
      go_(path_.empty() ? Vec2::Zero() : path_.front(), std::nullopt, options) {
  if (path_.size() > 1) go_.options().tolerance = std::max(waypoint_tolerance_, options.tolerance);
}

RobotCommand FollowPath::step(const RobotState& s) {
  while (next_ < path_.size()) {
    RobotCommand cmd = go_.step(s);
    if (!go_.done()) return cmd;
    if (++next_ >= path_.size()) break;
    // Intermediate waypoints are passed loosely so the robot does not stop at each one.
    go_.retarget(path_[next_]);
    if (next_ + 1 == path_.size()) go_.options().tolerance = final_tolerance_;
  }
  return {};
}

}  // namespace demir::control
