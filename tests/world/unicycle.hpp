#pragma once
// A trivial world for controller tests: a unicycle integrated exactly, with optional disc
// obstacles that the 8 IR sensors see. No engine, so a controller's logic is tested alone.
#include <demir/control/robot_model.hpp>
#include <demir/interfaces/world_model.hpp>

#include <cmath>
#include <vector>

namespace demir::test {

struct Unicycle {
  Pose2 pose;
  double radius{0.035};
  double max_speed{0.075};
  std::vector<std::pair<Vec2, double>> discs;  // obstacles: centre, radius
  control::RobotModel model;
  double min_clearance{1e9};  // least rim-to-rim gap to any disc seen while stepping

  [[nodiscard]] RobotState state() const {
    RobotState s;
    s.pose = pose;
    for (double a : control::RobotModel::kIrBearings) {
      s.proximity_angles.push_back(a);
      s.proximity.push_back(ray(pose.heading + a));
    }
    return s;
  }
  void step(const RobotCommand& c, double dt) {
    auto [v, w] = model.achievable(c, max_speed);
    pose.position += dt * v * Vec2{std::cos(pose.heading), std::sin(pose.heading)};
    pose.heading = wrap_angle(pose.heading + dt * w);
    for (const auto& [c0, r] : discs) min_clearance = std::min(min_clearance, distance(pose.position, c0) - r - radius);
  }
  // Ray from the rim along `a` against the discs, capped at the IR range.
  [[nodiscard]] double ray(double a) const {
    const Vec2 d{std::cos(a), std::sin(a)};
    const Vec2 o = pose.position + d * radius;
    double best = model.ir_range;
    for (const auto& [c, r] : discs) {
      const Vec2 oc = o - c;
      const double b = oc.dot(d), q = oc.squaredNorm() - r * r, disc = b * b - q;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t >= 0 && t < best) best = t;
    }
    return best;
  }
};

}  // namespace demir::test
