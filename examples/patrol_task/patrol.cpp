// patrol: an out-of-tree task type. The coalition gathers at the first waypoint of a route,
// then each member drives the route, lap after lap; the task is achieved when every lap is
// done. A patrol may watch an object: if the object is gone (stolen, lost), the patrol fails.
//
// relinfo:
//   route: [dock, [1.0, 2.0], ...]  # zone ids or [x, y] points in the arena (required, >= 1)
//   laps: 2                         # times around the route (default 1, >= 1)
//   watch: crate                    # an object that must stay in place (optional)
#include <demir/control/go_to_pose.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Route {
  std::vector<demir::Vec2> points;
  long laps{1};
  std::string watch;
};

// Reads the route; `check` also refuses what a mission must not say (validate()).
Route read(const demir::Task& task, const demir::Scenario& scenario, bool check) {
  const demir::Params& r = task.relinfo;
  if (check) r.allow({"route", "laps", "watch"});
  Route out;
  const demir::Params route = r.child("route");
  if (check && !r.has("route")) throw demir::InputError(r.empty() ? task.where : r.location(), "a patrol needs relinfo 'route'");
  if (check && !route.is_sequence()) r.fail("route", "'route' must be a list of zone ids or [x, y] points");
  for (std::size_t i = 0; i < route.size(); ++i) {
    const demir::Params p = route.at(i);
    demir::Vec2 at;
    if (p.is_sequence()) {
      at = p.as_vec2();
    } else {
      const std::string id = p.as_string();
      const demir::Zone* z = scenario.zone(id);
      if (z == nullptr) {
        if (check) p.fail("unknown zone '" + id + "' in the route");
        continue;
      }
      at = z->center;
    }
    if (check && (at.x() < 0 || at.y() < 0 || at.x() > scenario.arena.x() || at.y() > scenario.arena.y()))
      p.fail("waypoint is outside the arena");
    out.points.push_back(at);
  }
  if (check && out.points.empty()) r.fail("route", "a route needs at least one waypoint");
  out.laps = r.integer("laps", 1);
  if (check && out.laps < 1) r.fail("laps", "must be >= 1");
  out.watch = r.string("watch", "");
  if (check && !out.watch.empty() && scenario.object(out.watch) == nullptr)
    r.fail("watch", "unknown object '" + out.watch + "'");
  return out;
}

class PatrolExecution final : public demir::TaskExecution {
 public:
  PatrolExecution(Route route, double tolerance) : route_(std::move(route)), tolerance_(tolerance) {}

  demir::Progress step(demir::ExecutionContext& ctx) override {
    demir::Progress p;
    if (!route_.watch.empty() && !ctx.object_pose(route_.watch)) {
      p.status = demir::Progress::Status::failed;
      p.detail = "the watched object '" + route_.watch + "' is gone";
      return p;
    }
    const std::size_t total = route_.points.size() * static_cast<std::size_t>(route_.laps);
    // Without space there is nowhere to drive: the patrol is done once everyone is there.
    if (!ctx.spatial()) {
      p.in_place = true;
      if (ctx.coalition_in_place()) next_ = total;
    } else if (next_ == 0) {
      if (!reached(ctx, 0)) {
        drive(ctx, route_.points.front());
        p.detail = "going to the first waypoint";
        return p;
      }
      p.in_place = true;
    } else {
      p.in_place = true;
    }
    if (!ctx.coalition_in_place()) {
      ctx.command({});
      p.detail = "waiting for the coalition at the first waypoint";
      return p;
    }
    while (next_ < total && reached(ctx, next_)) ++next_;
    p.fraction = static_cast<double>(next_) / static_cast<double>(total);
    if (next_ >= total) {
      ctx.command({});
      p.status = demir::Progress::Status::achieved;
      p.detail = "patrol done";
      return p;
    }
    drive(ctx, route_.points[next_ % route_.points.size()]);
    p.detail = "patrolling";
    return p;
  }

  [[nodiscard]] std::string save() const override { return "next=" + std::to_string(next_); }
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const auto next = static_cast<std::size_t>(s.count("next"));
    if (!s.ok() || next > route_.points.size() * static_cast<std::size_t>(route_.laps)) return false;
    next_ = next;
    return true;
  }

 private:
  [[nodiscard]] bool reached(const demir::ExecutionContext& ctx, std::size_t i) const {
    return demir::distance(ctx.state().pose.position, route_.points[i % route_.points.size()]) <= tolerance_;
  }
  void drive(demir::ExecutionContext& ctx, const demir::Vec2& goal) {
    demir::control::GoToPoseOptions o;
    o.max_speed = ctx.spec().max_speed;
    o.tolerance = tolerance_ / 2;  // aim inside the tolerance, so arrival is certain
    if (!go_) go_.emplace(goal, std::nullopt, o);
    go_->retarget(goal);
    ctx.command(go_->step(ctx.state()));
  }

  Route route_;
  double tolerance_;
  std::size_t next_{0};  // waypoints visited so far, over all laps
  std::optional<demir::control::GoToPose> go_;
};

class Patrol final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Patrol(params); }
  explicit Patrol(const demir::Params& params) {
    params.allow({"tolerance", "speed"});
    tolerance_ = params.number("tolerance", 0.05, "m");
    speed_ = params.number("speed", 0.075, "m/s");
    if (!(tolerance_ > 0)) params.fail("tolerance", "must be > 0 m");
    if (!(speed_ > 0)) params.fail("speed", "must be > 0 m/s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    (void)read(task, scenario, true);
  }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true}; }

  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task,
                                                          const demir::WorldView& world) const override {
    const Route r = read(task, world.scenario(), false);
    if (!world.spatial() || r.points.empty()) return std::nullopt;
    return r.points.front();
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task,
                                                          const demir::WorldView& world) const override {
    const Route r = read(task, world.scenario(), false);
    if (!world.spatial() || r.points.empty()) return std::nullopt;
    return r.points.back();
  }
  // Time to drive the route at the nominal speed (the agents' estimate, Alg. 1).
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView& world) const override {
    if (!world.spatial()) return 0.0;
    const Route r = read(task, world.scenario(), false);
    double length = 0.0;
    for (long lap = 0; lap < r.laps; ++lap)
      for (std::size_t i = 0; i < r.points.size(); ++i)
        if (lap > 0 || i > 0) length += demir::distance(r.points[(i + r.points.size() - 1) % r.points.size()], r.points[i]);
    return length / speed_;
  }

  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task,
                                                            demir::ExecutionContext& ctx) const override {
    return std::make_unique<PatrolExecution>(read(task, ctx.scenario(), false), tolerance_);
  }

 private:
  double tolerance_{0.05};
  double speed_{0.075};
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Patrol, "patrol", "1.0.0",
                         "Drive a route of zones and points, lap after lap; fails if a watched object disappears",
                         R"(task_types:
  patrol:
    tolerance: 0.05  # m; a waypoint is reached this close (default 0.05)
    speed: 0.075     # m/s; nominal speed for the duration estimate (default 0.075)
# a task of this type:
#   - id: night-round
#     type: patrol
#     reqcap: camera
#     relinfo:
#       route: [dock, [1.0, 2.0], gate]  # zone ids or [x, y] points (required)
#       laps: 2                          # default 1
#       watch: crate                     # fails if this object disappears (optional)
)")
