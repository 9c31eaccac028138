#pragma once
// An idle robot's motion (idle_motion.cpp, docs/allocation.md): seeking news from out of range,
// else making way for the robots coming to a task.
#include "context.hpp"

#include <optional>
#include <set>
#include <utility>

namespace demir::agent {

class IdleMotion {
 public:
  explicit IdleMotion(Context& c) : c_(c) {}
  // The command of a robot that holds nothing; `bound`: it is auctioning (it stays put).
  [[nodiscard]] RobotCommand command(bool bound);
  void committed() { sought_.clear(); }  // it holds a task: the places it sought are forgotten

 private:
  // The task whose location to go to next, or none.
  [[nodiscard]] std::optional<std::pair<int, Vec2>> seek_target(bool bound) const;
  [[nodiscard]] std::optional<RobotCommand> seek(bool bound);  // the command towards it; none: no target
  // The command off the location of a task another coalition holds (none: stand still).
  [[nodiscard]] RobotCommand make_way(bool bound) const;

  Context& c_;
  std::set<int> sought_;  // task locations reached while seeking since the last commitment
};

}  // namespace demir::agent
