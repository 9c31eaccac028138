#pragma once
// Tells when a robot that is asked to move has not moved for a while (wedged against a wall or
// another robot): the task types then report failure instead of waiting for ever.
#include <demir/core/geometry.hpp>

namespace demir::planning {

class StuckMonitor {
 public:
  // Stuck after `window` s of wanting to move while staying within `radius` m of one spot.
  explicit StuckMonitor(double window = 10.0, double radius = 0.01) : window_(window), radius_(radius) {}
  // Call once per tick with the robot's position, whether it is meant to be moving, and dt.
  // "Meant to be moving" is whether it should get somewhere (on its way, pushing, sweeping),
  // not whether its controller commands motion: a GoToPose blocked by what its IR sees ahead
  // commands nothing, and that robot is stuck too.
  // Returns true once stuck (and keeps returning true until it moves again).
  bool update(const Vec2& position, bool moving, double dt) {
    if (!moving || !anchored_ || distance(position, anchor_) > radius_) {
      anchor_ = position;
      anchored_ = true;
      still_ = 0.0;
      return false;
    }
    still_ += dt;
    return still_ >= window_;
  }
  [[nodiscard]] double still_for() const { return still_; }

 private:
  double window_;
  double radius_;
  Vec2 anchor_{Vec2::Zero()};
  bool anchored_{false};
  double still_{0.0};
};

}  // namespace demir::planning
