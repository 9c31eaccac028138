#include <demir/control/push_object.hpp>

#include <algorithm>
#include <cmath>

namespace demir::control {

PushObject::PushObject(Vec2 goal, PushOptions options) : goal_(std::move(goal)), opt_(options), go_(goal_, std::nullopt, opt_.drive) {}

void PushObject::observe(const Pose2& object) {
  object_ = object;
  seen_ = true;
}

RobotCommand PushObject::step(const RobotState& s) {
  if (done_ || !s.alive || !seen_) return {};
  const Vec2 to_goal = goal_ - object_.position;
  const double remaining = to_goal.norm();
  if (remaining <= opt_.tolerance) {
    done_ = true;
    return {};
  }
  const Vec2 dir = to_goal / remaining;
  const Vec2 left{-dir.y(), dir.x()};
  const double push_heading = std::atan2(dir.y(), dir.x());
  const double contact = opt_.object_half + opt_.robot_radius;
  const Vec2 rel = s.pose.position - object_.position;
  const double along = rel.dot(dir);              // < 0: behind the object
  const double lateral = rel.dot(left) - opt_.lane;  // off this robot's lane

  if (phase_ == Phase::push) {
    const bool behind = along < -opt_.object_half;
    const bool touching = -along <= contact + opt_.lost_contact;
    const bool on_lane = std::abs(lateral) <= std::max(opt_.robot_radius, opt_.object_half * 0.5);
    if (!behind || !touching || !on_lane) phase_ = Phase::approach;
  }
  if (phase_ == Phase::approach) {
    const Vec2 behind_point = object_.position - dir * (contact + opt_.approach_gap) + left * opt_.lane;
    GoToPoseOptions o = opt_.drive;
    o.tolerance = 0.015;
    o.heading_tolerance = 0.08;
    // Within this radius of the object IR avoidance would fight the approach.
    o.avoid_off_radius = contact + opt_.approach_gap + 0.1;
    if (along > -contact) {
      // On the wrong side: go round the object first, on the side the robot is on.
      const double side = rel.dot(left) >= 0 ? 1.0 : -1.0;
      const Vec2 round = object_.position + left * side * (contact + opt_.approach_gap + 0.03) - dir * (contact + 0.01);
      go_ = GoToPose(round, std::nullopt, o);
      return go_.step(s);
    }
    go_ = GoToPose(behind_point, push_heading, o);
    RobotCommand cmd = go_.step(s);
    if (go_.done()) phase_ = Phase::push;
    else return cmd;
  }
  // Push: hold the push heading, steer back onto the lane, slow only near the goal.
  RobotCommand cmd;
  const double err = wrap_angle(push_heading - s.pose.heading);
  cmd.angular = std::clamp(opt_.drive.heading_gain * err - opt_.lane_gain * lateral * (std::abs(err) < 0.5 ? 1.0 : 0.0),
                           -opt_.drive.max_turn, opt_.drive.max_turn);
  cmd.linear = opt_.drive.max_speed * std::max(0.2, std::cos(err)) * std::min(1.0, std::max(0.3, remaining / opt_.drive.slow_radius));
  return cmd;
}

}  // namespace demir::control
