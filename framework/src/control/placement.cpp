#include <demir/control/placement.hpp>
#include <demir/core/error.hpp>

#include <algorithm>
#include <cmath>

namespace demir::control {

double footprint_radius(const WorldObject& o) {
  if (is_round(o)) return o.size.x() / 2.0;
  return 0.5 * std::hypot(o.size.x(), o.size.y());
}

bool is_round(const WorldObject& o) {
  if (o.kind == "box") return false;
  if (o.kind == "cylinder") return true;
  const std::string shape = o.extra.is_map() ? o.extra.string("shape", "cylinder") : "cylinder";
  return shape != "box";
}

Placer::Placer(const Scenario& scenario, std::uint64_t seed, double clearance)
    : scenario_(scenario), rng_(seed), clearance_(clearance) {}

double Placer::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

void Placer::occupy(const Vec2& center, double radius) { taken_.push_back({center, radius}); }

bool Placer::free(const Vec2& c, double r) const {
  for (const auto& ob : scenario_.obstacles) {
    // Distance from the disc's centre to the obstacle's (rotated) rectangle.
    const Vec2 d = c - ob.center;
    const double ch = std::cos(-ob.heading), sh = std::sin(-ob.heading);
    const Vec2 local{ch * d.x() - sh * d.y(), sh * d.x() + ch * d.y()};
    const Vec2 out{std::max(0.0, std::abs(local.x()) - ob.size.x() / 2), std::max(0.0, std::abs(local.y()) - ob.size.y() / 2)};
    if (out.norm() < r + clearance_) return false;
  }
  return std::none_of(taken_.begin(), taken_.end(),
                      [&](const Disc& t) { return (t.c - c).norm() < t.r + r + clearance_; });
}

Pose2 Placer::place(double radius, const std::string& what) {
  const double margin = radius + clearance_;
  const Vec2 span = scenario_.arena - Vec2::Constant(2.0 * margin);
  if (span.x() <= 0 || span.y() <= 0)
    throw InputError("cannot place " + what + ": it does not fit in the " + std::to_string(scenario_.arena.x()) + " m × " +
                     std::to_string(scenario_.arena.y()) + " m arena");
  // Rejection sampling: exact for uniform placement; the bound only fires on a packed arena.
  constexpr int kAttempts = 20000;
  for (int i = 0; i < kAttempts; ++i) {
    const Vec2 c{margin + uniform() * span.x(), margin + uniform() * span.y()};
    const double heading = wrap_angle((uniform() * 2.0 - 1.0) * M_PI);
    if (free(c, radius)) {
      taken_.push_back({c, radius});
      return {c, heading};
    }
  }
  throw InputError("cannot place " + what + " without overlap after " + std::to_string(kAttempts) +
                   " tries: the arena is too crowded; give poses or enlarge the arena");
}

}  // namespace demir::control
