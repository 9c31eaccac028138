#include <demir/control/go_to_pose.hpp>

#include <algorithm>
#include <cmath>

namespace demir::control {

GoToPose::GoToPose(Vec2 goal, std::optional<double> heading, GoToPoseOptions options)
    : goal_(std::move(goal)), heading_(heading), opt_(options) {}

void GoToPose::retarget(Vec2 goal, std::optional<double> heading) {
  goal_ = std::move(goal);
  heading_ = heading;
  done_ = false;
}

RobotCommand GoToPose::step(const RobotState& s) {
  RobotCommand cmd;
  if (done_ || !s.alive) return cmd;
  const Vec2 d = goal_ - s.pose.position;
  const double dist = d.norm();
  if (dist > opt_.tolerance) {
    const double err = wrap_angle(std::atan2(d.y(), d.x()) - s.pose.heading);
    cmd.angular = std::clamp(opt_.heading_gain * err, -opt_.max_turn, opt_.max_turn);
    // Turn first when the goal is behind; slow down near it so as not to overshoot.
    cmd.linear = opt_.max_speed * std::max(0.0, std::cos(err)) * std::min(1.0, dist / opt_.slow_radius);
    if (opt_.avoid && dist > opt_.avoid_off_radius) {
      // How blocked the front is, and on which side: the closer the reading, the more the
      // avoidance turn replaces the goal's pull, so the robot skirts what it sees.
      const std::size_t n = std::min(s.proximity.size(), s.proximity_angles.size());
      double front = 0.0, left = 0.0, right = 0.0, side_left = 0.0, side_right = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double a = wrap_angle(s.proximity_angles[i]);
        if (std::abs(a) > M_PI / 2 + 1e-3 || s.proximity[i] >= opt_.avoid_range) continue;
        const double closeness = 1.0 - std::max(0.0, s.proximity[i]) / opt_.avoid_range;
        if (std::abs(a) >= M_PI / 2 - 1e-3) {
          // Beside the robot: no block ahead, but do not let the goal turn it into the thing.
          (a > 0 ? side_left : side_right) = std::max(a > 0 ? side_left : side_right, closeness);
          continue;
        }
        front = std::max(front, closeness);
        (a > 0 ? left : right) = std::max(a > 0 ? left : right, closeness);
      }
      // Beside or before something, keep moving along it even when the goal is off to the side:
      // that is what gets the robot round the obstacle instead of waiting in front of it.
      const double skirting = std::max({front, side_left, side_right});
      if (skirting > 0.0) {
        const double towards = std::max(0.0, std::cos(err)), along = 0.5 * skirting;
        if (along > towards) cmd.linear = opt_.max_speed * along * std::min(1.0, dist / opt_.slow_radius);
      }
      if (front > 0.0) {
        const double away = right > left ? 1.0 : (left > right ? -1.0 : 1.0);  // a tie turns left
        cmd.angular = std::clamp((1.0 - front) * cmd.angular + front * away * opt_.avoid_gain, -opt_.max_turn, opt_.max_turn);
        cmd.linear *= 1.0 - front;
      }
      // Turning (nearly) in place sweeps nothing with a round body: only a robot that moves on is
      // kept from turning into what is beside it. Without this, a robot between two items (or an
      // item and a wall) with its goal behind could never turn round.
      const bool in_place = cmd.linear < 0.1 * opt_.max_speed;
      if (!in_place) {
        if (cmd.angular > 0) cmd.angular *= 1.0 - side_left;
        if (cmd.angular < 0) cmd.angular *= 1.0 - side_right;
      }
    }
    return cmd;
  }
  if (heading_) {
    const double err = wrap_angle(*heading_ - s.pose.heading);
    if (std::abs(err) > opt_.heading_tolerance) {
      cmd.angular = std::clamp(opt_.heading_gain * err, -opt_.max_turn, opt_.max_turn);
      return cmd;
    }
  }
  done_ = true;
  return cmd;
}

}  // namespace demir::control
