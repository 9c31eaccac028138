#include <demir/control/cover_region.hpp>
#include <demir/core/error.hpp>

#include <cmath>

namespace demir::control {

std::vector<Vec2> CoverRegion::lanes(Vec2 center, Vec2 size, double spacing, double margin) {
  if (!(spacing > 0.0)) throw InputError("cover region: lane spacing must be > 0 m");
  const Vec2 lo = center - size / 2 + Vec2::Constant(margin);
  const Vec2 hi = center + size / 2 - Vec2::Constant(margin);
  if (lo.x() > hi.x() || lo.y() > hi.y()) return {center};  // smaller than the margins: visit the centre
  std::vector<Vec2> w;
  const int n = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / spacing - 1e-9)) + 1);
  const double step = n > 1 ? (hi.y() - lo.y()) / (n - 1) : 0.0;
  for (int k = 0; k < n; ++k) {
    const double y = n > 1 ? lo.y() + k * step : center.y();
    // Alternate sweep direction: the boustrophedon.
    const bool forward = k % 2 == 0;
    w.emplace_back(forward ? lo.x() : hi.x(), y);
    w.emplace_back(forward ? hi.x() : lo.x(), y);
  }
  return w;
}

CoverRegion::CoverRegion(Vec2 center, Vec2 size, double spacing, GoToPoseOptions options, double margin)
    : path_(lanes(std::move(center), std::move(size), spacing, margin), options) {}

}  // namespace demir::control
