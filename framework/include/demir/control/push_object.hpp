#pragma once
// Push an object to a goal: get behind it (going round it when on the wrong side), face the
// goal, then drive through it while keeping contact and staying on the push line. Robots of a
// coalition push side by side, each on its own lane (`lane` m left of the object-to-goal line).
#include <demir/control/go_to_pose.hpp>

namespace demir::control {

struct PushOptions {
  double robot_radius{0.035};   // m
  double object_half{0.1};      // m, object's half extent along the push direction
  double lane{0.0};             // m, this robot's lateral offset from the push line (+ = left)
  double tolerance{0.05};       // m, object centre within this of the goal: done
  double approach_gap{0.03};    // m, gap left behind the object before pushing
  double lost_contact{0.06};    // m, a larger gap than this sends the robot back behind it
  double lane_gain{20.0};       // rad/s per m of lateral error while pushing
  GoToPoseOptions drive{};      // speeds and gains of the approach and of the push
};

class DEMIR_API PushObject final : public Controller {
 public:
  PushObject(Vec2 goal, PushOptions options = {});

  // The object's latest pose (ground truth or a belief); call before each step().
  void observe(const Pose2& object);
  RobotCommand step(const RobotState& state) override;
  [[nodiscard]] bool done() const override { return done_; }
  enum class Phase { approach, push };
  [[nodiscard]] Phase phase() const { return phase_; }

 private:
  Vec2 goal_;
  PushOptions opt_;
  Pose2 object_;
  bool seen_{false};
  bool done_{false};
  Phase phase_{Phase::approach};
  GoToPose go_;
};

}  // namespace demir::control
