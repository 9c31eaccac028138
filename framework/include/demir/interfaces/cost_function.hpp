#pragma once
// CostFunction: a robot's estimate of what a task costs it, in seconds (Table I of the paper).
// Called by the DPTSS selector to order the rough schedule and by a robot when it bids in an
// auction. A robot busy with a task estimates from that task's final location.
#include <demir/core/geometry.hpp>
#include <demir/interfaces/world_view.hpp>
#include <demir/mission/task.hpp>
#include <demir/mission/team.hpp>
#include <demir/plugin/plugin.hpp>

namespace demir {

class TaskType;

struct CostQuery {
  const Task& task;
  const RobotSpec& robot;
  Pose2 from;              // where the robot is, or will be when its current task ends
  const WorldView& world;  // the robot's beliefs about objects
  const TaskType* type{nullptr};  // the task's type, for its locations and duration
};

class DEMIR_API CostFunction : public Plugin {
 public:
  static constexpr plugin::Kind kind = plugin::Kind::cost_function;
  ~CostFunction() override;
  // Seconds, finite and >= 0; +infinity when this robot can never do the task. A function of the
  // query alone (the task, the robot, `from` and the objects' poses in `world`, not its clock):
  // an agent asks again only when `from` or what it believes of the objects changed.
  [[nodiscard]] virtual double cost(const CostQuery& query) const = 0;
};

}  // namespace demir
