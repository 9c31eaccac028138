#pragma once
// What summary.json says of each robot (docs/events.md): time busy and idle, path length, tasks
// achieved, whether it failed, and why its agent was lost (distributed runs).
#include <demir/core/geometry.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace demir::sim {

struct RobotStats {
  double busy{0}, idle{0}, path{0};
  int tasks{0};
  Vec2 last{Vec2::Zero()};
};

class TeamStats {
 public:
  // `start`: each robot's position at the start, by agent index.
  explicit TeamStats(const std::vector<Vec2>& start);
  void achieved(std::size_t robot) { ++robots_[robot].tasks; }
  void moved(std::size_t robot, const Vec2& to);
  void spent(std::size_t robot, bool busy, double dt) { (busy ? robots_[robot].busy : robots_[robot].idle) += dt; }
  [[nodiscard]] const RobotStats& robot(std::size_t i) const { return robots_[i]; }
  // Summed in id order, so the same run gives the same bits whatever the team's order.
  [[nodiscard]] double total_path(const std::vector<std::string>& ids) const;

 private:
  std::vector<RobotStats> robots_;
};

}  // namespace demir::sim
