#pragma once
// Cover a rectangular region boustrophedon-style: lanes along x, `spacing` apart in y, swept
// in alternating directions. The lanes are a FollowPath, so obstacle avoidance comes with it.
#include <demir/control/follow_path.hpp>

namespace demir::control {

class DEMIR_API CoverRegion final : public Controller {
 public:
  // `center`/`size`: the axis-aligned region (m); `margin` (m) is kept from its border.
  CoverRegion(Vec2 center, Vec2 size, double spacing, GoToPoseOptions options = {}, double margin = 0.05);

  // The lane waypoints, in sweep order.
  static std::vector<Vec2> lanes(Vec2 center, Vec2 size, double spacing, double margin);

  RobotCommand step(const RobotState& state) override { return path_.step(state); }
  [[nodiscard]] bool done() const override { return path_.done(); }
  [[nodiscard]] const std::vector<Vec2>& waypoints() const { return path_.waypoints(); }

 private:
  FollowPath path_;
};

}  // namespace demir::control
