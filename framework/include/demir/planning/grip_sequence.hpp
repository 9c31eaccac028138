#pragma once
// The approach-and-grip sequence the pick-up and deliver task types share: drive to a point
// `gap` short of the item, face it, close the gripper, and check that the world says it is held.
// Header-only so that each task-type plugin carries its own copy (no kernel ABI to keep).
#include <demir/control/go_to_pose.hpp>
#include <demir/interfaces/task_type.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace demir::planning {

class GripSequence {
 public:
  enum class Result { approaching, gripping, held, failed };

  GripSequence(std::string object, double item_radius, control::GoToPoseOptions drive, double gap = 0.01,
               int max_attempts = 20)
      : object_(std::move(object)), item_radius_(item_radius), drive_(drive), gap_(gap), max_attempts_(max_attempts) {
    drive_.tolerance = 0.01;
  }

  // One tick: commands the robot and says where the sequence stands; `why` explains a failure.
  Result step(ExecutionContext& ctx, std::string& why) {
    const RobotState& s = ctx.state();
    if (s.held == object_) {
      ctx.command({});
      return Result::held;
    }
    if (!s.held.empty()) {
      why = "holding another object '" + s.held + "'";
      return Result::failed;
    }
    const auto item = ctx.object_pose(object_);
    if (!item) {
      why = "object '" + object_ + "' is lost";
      return Result::failed;
    }
    const Vec2 to = item->position - s.pose.position;
    const double d = to.norm();
    const double contact = ctx.spec().radius + item_radius_ + gap_;
    const double bearing = std::atan2(to.y(), to.x());
    const double err = wrap_angle(bearing - s.pose.heading);
    if (d <= contact + 0.02) {
      if (std::abs(err) > 0.25) {  // inside the gripper's cone before closing it
        RobotCommand turn;
        turn.angular = std::clamp(3.0 * err, -drive_.max_turn, drive_.max_turn);
        ctx.command(turn);
        return Result::gripping;
      }
      if (++attempts_ > max_attempts_) {
        why = "could not grip '" + object_ + "' after " + std::to_string(max_attempts_) + " attempts";
        return Result::failed;
      }
      RobotCommand grip;
      grip.grip = RobotCommand::Grip::grip;
      grip.grip_object = object_;
      ctx.command(grip);
      return Result::gripping;
    }
    const Vec2 goal = item->position - to / std::max(d, 1e-9) * contact;
    if (!go_) go_.emplace(goal, bearing, drive_);
    else go_->retarget(goal, bearing);
    ctx.command(go_->step(s));
    return Result::approaching;
  }

  [[nodiscard]] int attempts() const { return attempts_; }

 private:
  std::string object_;
  double item_radius_;
  control::GoToPoseOptions drive_;
  double gap_;
  int max_attempts_;
  int attempts_{0};
  std::optional<control::GoToPose> go_;
};

}  // namespace demir::planning
