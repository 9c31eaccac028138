// time-to-transport (Table I: Deliver, Push): the time to reach the object plus the time to carry
// or push it from where it is to its destination (the task type's start and final locations),
// the second leg at `transport_speed` × the robot's maximum speed (pushing is slower).
#include <demir/planning/eligibility.hpp>
#include <demir/planning/travel_estimator.hpp>
#include <demir/sdk/register.hpp>

#include <cmath>
#include <limits>

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class TimeToTransport final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { (void)TimeToTransport(params); }
  explicit TimeToTransport(const demir::Params& params) : travel_(params) {
    auto keys = demir::planning::TravelEstimator::keys();
    keys.push_back("transport_speed");
    params.allow(keys);
    ratio_ = params.number("transport_speed", 1.0, "");
    if (!(ratio_ > 0.0 && ratio_ <= 1.0)) params.fail("transport_speed", "'transport_speed': must be in (0, 1], a fraction of max speed");
  }

  [[nodiscard]] double cost(const demir::CostQuery& q) const override {
    if (!demir::planning::eligible(q)) return kInfinity;
    if (!q.world.spatial()) return 0.0;
    if (q.type == nullptr) return kInfinity;  // without its type the destination is unknown
    const auto object = q.type->start_location(q.task, q.world);
    const auto goal = q.type->final_location(q.task, q.world);
    if (!object || !goal) return kInfinity;  // object believed gone
    if (!(q.robot.max_speed > 0.0)) return kInfinity;
    const auto& s = q.world.scenario();
    const double reach = travel_.distance(s, q.robot.radius, q.from.position, *object);
    const double carry = travel_.distance(s, q.robot.radius, *object, *goal);
    const double t = reach / q.robot.max_speed + carry / (ratio_ * q.robot.max_speed);
    return std::isfinite(t) ? t : kInfinity;
  }

 private:
  demir::planning::TravelEstimator travel_;
  double ratio_{1.0};
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(TimeToTransport, "time-to-transport", "1.0.0",
                             "Table I (deliver, push): time to reach the object plus time to carry/push it to the destination",
                             R"(cost_functions:
  push:                    # task type id this cost function is chosen for
    id: time-to-transport
    params:
      planner: straight    # straight | astar: A* around the scenario's obstacles (default straight)
      grid: 0.05           # m; A* grid cell size (default 0.05, >= 0.005)
      transport_speed: 1.0 # fraction of max speed while carrying/pushing, in (0, 1] (default 1.0)
)")
