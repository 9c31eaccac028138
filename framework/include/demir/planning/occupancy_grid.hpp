#pragma once
// A grid over the arena marking the cells a robot's centre cannot occupy: the scenario's known
// obstacles (rotated boxes) and the walls, each grown by the robot's radius so that a path over
// free cells keeps the whole body clear. Objects (items, boxes) are not obstacles: they move.
#include <demir/core/export.hpp>
#include <demir/core/geometry.hpp>
#include <demir/mission/scenario.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace demir::planning {

struct Cell {
  int x{0};
  int y{0};
  friend bool operator==(const Cell&, const Cell&) = default;
};

class DEMIR_API OccupancyGrid {
 public:
  // `resolution` (m, > 0): cell side; `inflation` (m, >= 0): added around every obstacle and wall.
  // Throws InputError for a bad resolution or arena, or a grid too large (> 4M cells).
  OccupancyGrid(const Scenario& scenario, double resolution, double inflation);

  [[nodiscard]] int width() const { return w_; }
  [[nodiscard]] int height() const { return h_; }
  [[nodiscard]] double resolution() const { return res_; }
  [[nodiscard]] bool inside(const Cell& c) const { return c.x >= 0 && c.y >= 0 && c.x < w_ && c.y < h_; }
  [[nodiscard]] bool blocked(const Cell& c) const { return !inside(c) || occ_[index(c)] != 0; }
  [[nodiscard]] std::size_t index(const Cell& c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(c.x);
  }
  // The cell containing p (possibly outside the grid).
  [[nodiscard]] Cell cell(const Vec2& p) const;
  [[nodiscard]] Vec2 center(const Cell& c) const;
  // The free cell nearest to p within `radius` m, or nullopt (p inside an obstacle, say).
  [[nodiscard]] std::optional<Cell> nearest_free(const Vec2& p, double radius) const;
  [[nodiscard]] std::size_t free_cells() const;

 private:
  int w_{0}, h_{0};
  double res_{0.05};
  std::vector<std::uint8_t> occ_;
};

}  // namespace demir::planning
