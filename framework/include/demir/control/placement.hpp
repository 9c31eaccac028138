#pragma once
// Seeded random placement of robots and objects that the mission left without a pose: uniform
// in the arena, away from the walls, obstacles and everything placed before, never overlapping.
// Lives beside the controllers because every world model (Box2D, ODE, kinematic) needs the same
// placement for the same seed, and the kernel is the one place they all link.
//
// The RNG is std::mt19937_64, whose sequence the standard fixes; the mapping to [0, 1) is ours
// (53 high bits), because std::uniform_real_distribution differs between standard libraries.
#include <demir/core/geometry.hpp>
#include <demir/core/export.hpp>
#include <demir/mission/scenario.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace demir::control {

class DEMIR_API Placer {
 public:
  // `clearance` (m): the least gap kept between any two placed footprints and the walls.
  Placer(const Scenario& scenario, std::uint64_t seed, double clearance = 0.02);

  // Declares a footprint that is already there (a given pose): later placements avoid it.
  void occupy(const Vec2& center, double radius);
  // A free pose for a disc of `radius`; throws InputError naming `what` when the arena is too full.
  Pose2 place(double radius, const std::string& what);

  // Uniform in [0, 1), portable: the 53 high bits of one 64-bit draw.
  double uniform();

 private:
  [[nodiscard]] bool free(const Vec2& c, double radius) const;
  struct Disc {
    Vec2 c;
    double r;
  };
  const Scenario& scenario_;
  std::mt19937_64 rng_;
  double clearance_;
  std::vector<Disc> taken_;
};

// Radius of the disc bounding an object's footprint (a cylinder's is size.x/2).
DEMIR_API double footprint_radius(const WorldObject& o);
// Whether an object is a cylinder (round footprint): items default to cylinders, "shape: box" makes
// them boxes; boxes are boxes.
DEMIR_API bool is_round(const WorldObject& o);

}  // namespace demir::control
