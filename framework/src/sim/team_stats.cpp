#include "team_stats.hpp"

#include <algorithm>

namespace demir::sim {

TeamStats::TeamStats(const std::vector<Vec2>& start) : robots_(start.size()) {
  for (std::size_t i = 0; i < start.size(); ++i) robots_[i].last = start[i];
}

void TeamStats::moved(std::size_t robot, const Vec2& to) {
  auto& s = robots_[robot];
  s.path += distance(s.last, to);
  s.last = to;
}

double TeamStats::total_path(const std::vector<std::string>& ids) const {
  std::vector<std::size_t> by_id(ids.size());
  for (std::size_t i = 0; i < by_id.size(); ++i) by_id[i] = i;
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  double total = 0;
  for (const std::size_t i : by_id) total += robots_[i].path;
  return total;
}

}  // namespace demir::sim
