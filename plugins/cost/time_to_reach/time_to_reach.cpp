// time-to-reach (Table I: Locate, Pick-up): the time for the robot to drive to the object (the
// task type's start location, i.e. the robot's belief of where the object is) at its maximum
// speed, straight or along an A* path around the known obstacles. An object the robot believes
// gone cannot be reached: +infinity.
#include <demir/planning/eligibility.hpp>
#include <demir/planning/travel_estimator.hpp>
#include <demir/sdk/register.hpp>

#include <cmath>
#include <limits>

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class TimeToReach final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { (void)TimeToReach(params); }
  explicit TimeToReach(const demir::Params& params) : travel_(params) { params.allow(demir::planning::TravelEstimator::keys()); }

  [[nodiscard]] double cost(const demir::CostQuery& q) const override {
    if (!demir::planning::eligible(q)) return kInfinity;
    if (!q.world.spatial()) return 0.0;  // no space, no travel
    std::optional<demir::Vec2> at;
    if (q.type != nullptr) at = q.type->start_location(q.task, q.world);
    if (!at && q.task.relinfo.has("object")) {
      const auto pose = q.world.object_pose(q.task.relinfo.string("object", ""));
      if (!pose) return kInfinity;  // believed gone
      at = pose->position;
    }
    if (!at) return 0.0;  // the task happens wherever the robot is
    const double d = travel_.distance(q.world.scenario(), q.robot.radius, q.from.position, *at);
    if (!std::isfinite(d)) return kInfinity;
    if (d == 0.0) return 0.0;
    return q.robot.max_speed > 0.0 ? d / q.robot.max_speed : kInfinity;
  }

 private:
  demir::planning::TravelEstimator travel_;
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(TimeToReach, "time-to-reach", "1.0.0",
                             "Table I (locate, pick-up): time to reach the object at the robot's max speed, straight or A*",
                             R"(cost_functions:
  pickup:                  # task type id this cost function is chosen for
    id: time-to-reach
    params:
      planner: straight    # straight | astar: A* around the scenario's obstacles (default straight)
      grid: 0.05           # m; A* grid cell size (default 0.05, >= 0.005)
)")
