// travel-time (Table I of the paper, for tasks done at a place): the time to drive straight to
// where the task begins at full speed, plus the task's own estimated duration. In a world
// without space the task type gives no start location, so travel costs nothing.
#include <demir/interfaces/task_type.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A robot fits a task when it can fill one of its slots and has what the type always needs.
bool can_do(const demir::CostQuery& q) {
  if (q.type != nullptr) {
    auto extra = q.type->required_capabilities();
    std::sort(extra.begin(), extra.end());
    if (!q.robot.has_all(extra)) return false;
  }
  if (q.task.slots.empty()) return true;
  return std::any_of(q.task.slots.begin(), q.task.slots.end(),
                     [&](const demir::Slot& s) { return q.robot.has_all(s.capabilities); });
}

class TravelTime final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { (void)TravelTime(params); }
  explicit TravelTime(const demir::Params& params) {
    params.allow({"duration_weight"});
    duration_weight_ = params.number("duration_weight", 1.0, "");
  }

  [[nodiscard]] double cost(const demir::CostQuery& q) const override {
    if (!can_do(q)) return kInfinity;
    // Without its type the task has no known place or duration: only an unknown, zero estimate.
    if (q.type == nullptr) return 0.0;
    double travel = 0.0;
    if (q.world.spatial()) {
      if (const auto start = q.type->start_location(q.task, q.world)) {
        const double d = demir::distance(q.from.position, *start);
        if (!std::isfinite(d)) return kInfinity;
        if (d > 0.0) {
          if (!(q.robot.max_speed > 0.0)) return kInfinity;  // it can never get there
          travel = d / q.robot.max_speed;
        }
      }
    }
    const double work = q.type->estimated_duration(q.task, q.world);
    const double total = travel + duration_weight_ * (std::isfinite(work) && work > 0.0 ? work : 0.0);
    return std::isfinite(total) ? total : kInfinity;
  }

 private:
  double duration_weight_{1.0};
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(TravelTime, "travel-time", "1.0.0",
                             "Straight-line distance to the task's start over the robot's max speed, plus its estimated duration",
                             R"(cost_functions:
  work:                    # task type id this cost function is chosen for
    id: travel-time
    params:
      duration_weight: 1.0 # dimensionless; weight of the task's estimated duration (default 1.0)
)")
