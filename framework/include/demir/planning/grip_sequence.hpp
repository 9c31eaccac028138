#pragma once
// The approach-and-grip sequence the pick-up and deliver task types share: drive to a point
// `gap` short of the item, face it, close the gripper, and check that the world says it is held.
// The item's position is the caller's estimate (the belief, or its own tracker's), sharpened on
// the last centimetres by what the front IR sensors see. When the grip does not take there, the
// item is not where it was believed: an ItemSearch around that position looks for it with the IR
// sensors and the gripper tries each candidate; only an exhausted search is a failure, so the
// task is re-auctioned. Header-only so that each task-type plugin carries its own copy.
#include <demir/control/go_to_pose.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/planning/item_search.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace demir::planning {

class GripSequence {
 public:
  enum class Result { approaching, gripping, searching, held, failed };

  GripSequence(std::string object, double item_radius, control::GoToPoseOptions drive, double gap = 0.01,
               int max_attempts = 20, ItemSearchOptions search = {})
      : object_(std::move(object)), item_radius_(item_radius), drive_(drive), gap_(gap), max_attempts_(max_attempts),
        search_options_(search) {
    drive_.tolerance = 0.01;
  }

  // One tick toward holding the item believed at `believed` (nullopt: believed gone). Commands
  // the robot and says where the sequence stands; `why` explains a failure.
  Result step(ExecutionContext& ctx, const std::optional<Vec2>& believed, std::string& why) {
    const RobotState& s = ctx.state();
    if (s.held == object_) {
      ctx.command({});
      return Result::held;
    }
    if (!s.held.empty()) {
      why = "holding another object '" + s.held + "'";
      return Result::failed;
    }
    if (!believed) {
      why = "object '" + object_ + "' is lost";
      return Result::failed;
    }
    // A belief that moved (someone saw the item, or the carrier's own estimate changed) is news
    // sharper than any search: start again from it.
    if (!believed_ || distance(*believed, *believed_) > 0.05) {
      believed_ = believed;
      where_ = *believed;
      search_.reset();
      searching_ = false;
      restart_grip();
    }
    if (searching_) {
      const auto r = search_->step(ctx);
      if (r == ItemSearch::Result::exhausted) {
        why = "could not find '" + object_ + "' within " + std::to_string(search_options_.radius).substr(0, 4) +
              " m of where it was believed (" + std::to_string(search_->tried()) + " candidates tried)";
        return Result::failed;
      }
      if (r == ItemSearch::Result::searching) return Result::searching;
      where_ = search_->candidate();
      searching_ = false;
      restart_grip();
    }
    if (const auto seen = ItemSearch::seen_near(s, ctx.spec().radius, item_radius_, search_options_.ir_range, where_, 0.05))
      where_ = *seen;
    const Vec2 to = where_ - s.pose.position;
    const double d = to.norm();
    const double contact = ctx.spec().radius + item_radius_ + gap_;
    const double bearing = std::atan2(to.y(), to.x());
    const double err = wrap_angle(bearing - s.pose.heading);
    // Within the approach's tolerance of the contact point: inside the gripper's reach with room
    // to spare (the worlds' reach is 3 cm rim to rim; this leaves `gap` + 1.2 cm).
    if (d <= contact + 0.012) {
      if (std::abs(err) > 0.25) {  // inside the gripper's cone before closing it
        RobotCommand turn;
        turn.angular = std::clamp(3.0 * err, -drive_.max_turn, drive_.max_turn);
        ctx.command(turn);
        return Result::gripping;
      }
      if (++attempts_ > max_attempts_) {
        // Not within reach where we thought: look for it.
        if (!search_) search_.emplace(*believed_, ctx.scenario(), ctx.spec().radius, item_radius_, drive_, search_options_);
        search_->reject(where_);
        searching_ = true;
        ctx.command({});
        return Result::searching;
      }
      RobotCommand grip;
      grip.grip = RobotCommand::Grip::grip;
      grip.grip_object = object_;
      ctx.command(grip);
      return Result::gripping;
    }
    const Vec2 goal = where_ - to / std::max(d, 1e-9) * contact;
    if (!go_) go_.emplace(goal, bearing, drive_);
    else go_->retarget(goal, bearing);
    ctx.command(go_->step(s));
    return Result::approaching;
  }

  [[nodiscard]] int attempts() const { return attempts_; }
  // A restored execution (TaskExecution::restore) carries on counting grip attempts at this spot.
  void resume(int attempts) { attempts_ = attempts; }
  [[nodiscard]] bool searching() const { return searching_; }
  [[nodiscard]] int candidates_tried() const { return search_ ? search_->tried() : 0; }
  // Where the sequence now thinks the item is.
  [[nodiscard]] Vec2 where() const { return where_; }

 private:
  void restart_grip() {
    attempts_ = 0;
    go_.reset();
  }

  std::string object_;
  double item_radius_;
  control::GoToPoseOptions drive_;
  double gap_;
  int max_attempts_;
  ItemSearchOptions search_options_;
  int attempts_{0};
  std::optional<Vec2> believed_;
  Vec2 where_{Vec2::Zero()};
  std::optional<ItemSearch> search_;
  bool searching_{false};
  std::optional<control::GoToPose> go_;
};

}  // namespace demir::planning
