#pragma once
// Planar geometry shared by every part of demir. Units: metres and radians.
#include <Eigen/Core>
#include <cmath>

namespace demir {

using Vec2 = Eigen::Vector2d;

// A robot's or object's pose on the ground plane; heading is counter-clockwise from +x.
struct Pose2 {
  Vec2 position{Vec2::Zero()};
  double heading{0.0};
};

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

inline double distance(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

}  // namespace demir
