#pragma once
// A task execution's own estimate of where an object is. In a run, ExecutionContext::object_pose
// is the robot's belief, which only a camera sighting updates: a robot without a camera that
// pushes a box or carries an item would never see it move. So the estimate follows, in order:
// the robot's own camera; a belief that changed (someone saw it); otherwise what the task type
// infers from the robot's own body (`set`: the item in the gripper, the box against the bumper).
// Header-only, so each task-type plugin carries its own copy.
#include <demir/interfaces/task_type.hpp>

#include <optional>
#include <string>

namespace demir::planning {

class ObjectTracker {
 public:
  explicit ObjectTracker(std::string id) : id_(std::move(id)) {}

  // The current estimate; nullopt once the object is believed gone and not in sight.
  std::optional<Pose2> update(const ExecutionContext& ctx) {
    for (const auto& d : ctx.state().seen)
      if (d.object == id_) {
        estimate_ = d.pose;
        return estimate_;
      }
    const auto belief = ctx.object_pose(id_);
    if (!belief) {
      estimate_.reset();
      last_belief_.reset();
      return std::nullopt;
    }
    const bool changed = !last_belief_ || belief->position != last_belief_->position || belief->heading != last_belief_->heading;
    if (changed && last_belief_) live_ = true;
    if (changed || !estimate_) estimate_ = belief;
    last_belief_ = belief;
    return estimate_;
  }
  // What the robot's own body says about the object (dead reckoning). Used only while the belief
  // has never changed since the execution began: once it does, someone perceives the object and
  // the sightings are sharper than the body's guess.
  void infer(const Pose2& p) {
    if (!live_) estimate_ = p;
  }
  [[nodiscard]] bool live() const { return live_; }
  [[nodiscard]] const std::optional<Pose2>& estimate() const { return estimate_; }

 private:
  std::string id_;
  std::optional<Pose2> estimate_;
  std::optional<Pose2> last_belief_;
  bool live_{false};
};

}  // namespace demir::planning
