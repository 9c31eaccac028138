#pragma once
// An axis-aligned region of the arena named in a task's relinfo, either by a zone id
// (`region: dock`) or written out (`region: {center: [x, y], size: [w, h]}`). Shared by the
// task types that work on an area (clean, inspect) and the cost functions that price them.
#include <demir/config/params.hpp>
#include <demir/mission/scenario.hpp>

#include <string>
#include <vector>

namespace demir::planning {

struct Region {
  Vec2 center{Vec2::Zero()};
  Vec2 size{Vec2::Zero()};  // m, > 0 each
  [[nodiscard]] bool contains(const Vec2& p) const {
    return std::abs(p.x() - center.x()) <= size.x() / 2 && std::abs(p.y() - center.y()) <= size.y() / 2;
  }
};

// Reads relinfo[key]; throws InputError at the offending key for an unknown zone (nearest id
// suggested), a bad shape, a non-positive size or a region outside the arena.
DEMIR_API Region read_region(const Params& relinfo, const std::string& key, const Scenario& scenario);

// The k-th of n equal strips (split along y) of a region: one coalition member's share.
DEMIR_API Region strip(const Region& r, int k, int n);

// Length (m) of the boustrophedon path CoverRegion drives over `r` at `lane_width`, `margin`.
DEMIR_API double coverage_length(const Region& r, double lane_width, double margin);

}  // namespace demir::planning
