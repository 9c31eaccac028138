// time-to-cover (Table I: Clean): the time to reach the region plus the time to sweep this
// robot's share of it (one of reqno equal strips) boustrophedon-style at the task's lane width,
// exactly the lanes the clean task type drives.
#include <demir/control/cover_region.hpp>
#include <demir/planning/eligibility.hpp>
#include <demir/planning/region.hpp>
#include <demir/planning/travel_estimator.hpp>
#include <demir/sdk/register.hpp>

#include <cmath>
#include <limits>

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class TimeToCover final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { (void)TimeToCover(params); }
  explicit TimeToCover(const demir::Params& params) : travel_(params) {
    auto keys = demir::planning::TravelEstimator::keys();
    keys.insert(keys.end(), {"lane_width", "margin"});
    params.allow(keys);
    lane_width_ = params.number("lane_width", 0.07, "m");
    if (params.has("margin")) margin_ = params.number("margin", 0.0, "m");
    if (!(lane_width_ > 0.0)) params.fail("lane_width", "'lane_width': must be > 0 m");
  }

  [[nodiscard]] double cost(const demir::CostQuery& q) const override {
    if (!demir::planning::eligible(q)) return kInfinity;
    if (!q.world.spatial()) return 0.0;
    if (!(q.robot.max_speed > 0.0)) return kInfinity;
    const auto& s = q.world.scenario();
    demir::planning::Region region;
    try {
      region = demir::planning::read_region(q.task.relinfo, "region", s);
    } catch (const demir::InputError&) {
      return kInfinity;  // not a coverage task: validation reports it, a cost cannot
    }
    const double lane = q.task.relinfo.number("lane_width", lane_width_, "m");
    if (!(lane > 0.0)) return kInfinity;
    const int n = std::max(1, q.task.reqno());
    const auto share = demir::planning::strip(region, 0, n);
    const auto lanes = demir::control::CoverRegion::lanes(share.center, share.size, lane, margin_.value_or(q.robot.radius));
    std::optional<demir::Vec2> entry;
    if (q.type != nullptr) entry = q.type->start_location(q.task, q.world);
    const demir::Vec2 first = entry.value_or(lanes.front());
    const double reach = travel_.distance(s, q.robot.radius, q.from.position, first);
    const double sweep = demir::planning::coverage_length(share, lane, margin_.value_or(q.robot.radius));
    const double t = (reach + sweep) / q.robot.max_speed;
    return std::isfinite(t) ? t : kInfinity;
  }

 private:
  demir::planning::TravelEstimator travel_;
  double lane_width_{0.07};
  std::optional<double> margin_;  // absent: the robot's radius, as the clean task type does
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(TimeToCover, "time-to-cover", "1.0.0",
                             "Table I (clean): time to reach the region plus time to sweep this robot's strip at the lane width",
                             R"(cost_functions:
  clean:                   # task type id this cost function is chosen for
    id: time-to-cover
    params:
      planner: straight    # straight | astar: A* around the scenario's obstacles (default straight)
      grid: 0.05           # m; A* grid cell size (default 0.05, >= 0.005)
      lane_width: 0.07     # m; used when the task's relinfo gives none (default 0.07)
      margin: 0.035        # m; lanes kept this far from the border (default: the robot's radius, as clean does)
)")
