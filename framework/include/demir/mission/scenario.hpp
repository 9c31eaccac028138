#pragma once
// The physical side of a mission: the arena and the objects and zones its tasks refer to.
// World models build their worlds from it; task types look objects and zones up by id.
#include <demir/config/params.hpp>
#include <demir/core/geometry.hpp>

#include <optional>
#include <string>
#include <vector>

namespace demir {

struct Obstacle {
  Vec2 center{Vec2::Zero()};
  Vec2 size{Vec2::Zero()};  // m, axis-aligned box extents (width, depth)
  double heading{0.0};      // rad
};

struct WorldObject {
  std::string id;
  std::string kind;           // "item" (grippable), "box" (pushable), "cylinder", ...
  std::optional<Pose2> pose;  // absent: placed at random from the seed, with no overlap
  Vec2 size{0.04, 0.04};      // m; a cylinder's diameter is size.x()
  double mass{0.05};          // kg
  double friction{0.5};       // ground friction coefficient
  Params extra;               // anything else the mission says about it
  SourceLocation where;
};

struct Zone {
  std::string id;
  Vec2 center{Vec2::Zero()};
  Vec2 size{0.2, 0.2};  // m, axis-aligned rectangle
  SourceLocation where;
  [[nodiscard]] bool contains(const Vec2& p) const {
    return std::abs(p.x() - center.x()) <= size.x() / 2 && std::abs(p.y() - center.y()) <= size.y() / 2;
  }
};

struct Scenario {
  Vec2 arena{5.0, 5.0};  // m; the arena spans [0, x] × [0, y], walls on its border
  bool walls{true};
  std::vector<Obstacle> obstacles;
  std::vector<WorldObject> objects;
  std::vector<Zone> zones;

  [[nodiscard]] const WorldObject* object(const std::string& id) const {
    for (const auto& o : objects)
      if (o.id == id) return &o;
    return nullptr;
  }
  [[nodiscard]] const Zone* zone(const std::string& id) const {
    for (const auto& z : zones)
      if (z.id == id) return &z;
    return nullptr;
  }
};

}  // namespace demir
