// clean (Table I: Clean): cover a region — a zone id or {center, size} — boustrophedon-style at
// `lane_width`, with the control library's CoverRegion. A coalition splits the region into equal
// strips along y, one per member in coalition order; each member drives to the first lane of its
// strip (in_place there) and sweeps it while the coalition is in place. Fails when stuck.
#include <demir/control/cover_region.hpp>
#include <demir/planning/region.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <utility>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{10.0};
  double lane_width{0.07};
  std::optional<double> margin;  // m; absent: the robot's radius, so the footprint reaches the border
  double speed{0.075};
  double waypoint_tolerance{0.01};
};

int member_index(const demir::ExecutionContext& ctx, int& n) {
  const auto& c = ctx.coalition();
  n = std::max<int>(1, static_cast<int>(c.size()));
  const auto me = std::find(c.begin(), c.end(), ctx.self());
  return me == c.end() ? 0 : static_cast<int>(me - c.begin());
}

class CleanExecution final : public demir::TaskExecution {
 public:
  CleanExecution(const demir::Task& task, demir::ExecutionContext& ctx, const Settings& s)
      : stuck_(s.stuck_time) {
    const auto region = demir::planning::read_region(task.relinfo, "region", ctx.scenario());
    const double lane = task.relinfo.number("lane_width", s.lane_width, "m");
    int n = 1;
    const int k = member_index(ctx, n);
    share_ = demir::planning::strip(region, k, n);
    demir::control::GoToPoseOptions o;
    o.max_speed = ctx.spec().max_speed;
    o.tolerance = 0.02;
    // CoverRegion's own lanes, followed as a FollowPath so that progress can count them.
    cover_.emplace(demir::control::CoverRegion::lanes(share_.center, share_.size, lane, s.margin.value_or(ctx.spec().radius)), o,
                   s.waypoint_tolerance);
    demir::control::GoToPoseOptions a = o;
    go_.emplace(cover_->waypoints().front(), std::nullopt, a);
  }

  Progress step(demir::ExecutionContext& ctx) override {
    Progress p;
    if (!ctx.spatial()) {
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.in_place = true;
      return p;
    }
    const auto& st = ctx.state();
    // A restored in_place was the saver's, who may be another robot standing elsewhere: the
    // approach below checks it again (and is done at once where the saver stood).
    if (std::exchange(recheck_place_, false)) in_place_ = false;
    if (!in_place_) {
      const auto cmd = go_->step(st);
      if (go_->done()) {
        in_place_ = true;
      } else {
        ctx.command(cmd);
        if (stuck_.update(st.pose.position, true, ctx.dt()))
          return p.failure("stuck on the way to the region");
        p.detail = "going to the region";
        return p;
      }
    }
    p.in_place = true;
    if (!ctx.coalition_in_place()) {
      ctx.command({});
      p.detail = "waiting for the coalition";
      return p;
    }
    const auto cmd = cover_->step(st);
    ctx.command(cmd);
    const auto total = cover_->waypoints().size();
    p.fraction = total > 0 ? std::min(0.99, static_cast<double>(cover_->next_waypoint()) / static_cast<double>(total)) : 0.0;
    if (cover_->done()) {
      ctx.command({});
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.detail = "region covered";
      return p;
    }
    if (stuck_.update(st.pose.position, true, ctx.dt())) return p.failure("stuck while cleaning");
    p.detail = "cleaning";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter()
        .flag("in_place", in_place_)
        .count("next_waypoint", static_cast<long>(cover_->next_waypoint()))
        .str();
  }
  // The lanes already swept are replayed through the FollowPath (a state at each waypoint
  // passes it), so the path resumes at the saved waypoint.
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const bool in_place = s.flag("in_place");
    const auto next = static_cast<std::size_t>(s.count("next_waypoint"));
    if (!s.ok() || next > cover_->waypoints().size()) return false;
    auto path = *cover_;
    for (std::size_t k = 0; k < next && path.next_waypoint() == k; ++k) {
      demir::RobotState at;
      at.pose.position = path.waypoints()[k];
      (void)path.step(at);
    }
    if (path.next_waypoint() != next) return false;
    cover_ = std::move(path);
    in_place_ = in_place, recheck_place_ = true;
    return true;
  }

 private:
  demir::planning::Region share_;
  demir::planning::StuckMonitor stuck_;
  std::optional<demir::control::FollowPath> cover_;
  std::optional<demir::control::GoToPose> go_;
  bool in_place_{false};
  bool recheck_place_{false};  // restored: in_place_ is the saver's
};

class Clean final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Clean(params); }
  explicit Clean(const demir::Params& params) {
    params.allow({"stuck_time", "lane_width", "margin", "speed", "waypoint_tolerance"});
    s_.stuck_time = params.number("stuck_time", 10.0, "s");
    s_.lane_width = params.number("lane_width", 0.07, "m");
    if (params.has("margin")) s_.margin = params.number("margin", 0.0, "m");
    s_.speed = params.number("speed", 0.075, "m/s");
    s_.waypoint_tolerance = params.number("waypoint_tolerance", 0.01, "m");
    if (!(s_.waypoint_tolerance > 0.0)) params.fail("waypoint_tolerance", "'waypoint_tolerance': must be > 0 m");
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
    if (!(s_.lane_width > 0.0)) params.fail("lane_width", "'lane_width': must be > 0 m");
    if (!(s_.speed > 0.0)) params.fail("speed", "'speed': must be > 0 m/s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    const auto& r = task.relinfo;
    r.allow({"region", "lane_width"});
    (void)demir::planning::read_region(r, "region", scenario);
    if (r.has("lane_width") && !(r.number("lane_width", 0.0, "m") > 0.0)) r.fail("lane_width", "'lane_width': must be > 0 m");
  }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-cover"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return std::nullopt;
    const auto lanes = lanes_of(task, w, 0);
    return lanes.front();
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return std::nullopt;
    return lanes_of(task, w, std::max(1, task.reqno()) - 1).back();
  }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return 0.0;
    const auto region = demir::planning::read_region(task.relinfo, "region", w.scenario());
    const auto share = demir::planning::strip(region, 0, std::max(1, task.reqno()));
    return demir::planning::coverage_length(share, lane_width(task), margin()) / s_.speed;
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<CleanExecution>(task, ctx, s_);
  }

 private:
  [[nodiscard]] double lane_width(const demir::Task& task) const { return task.relinfo.number("lane_width", s_.lane_width, "m"); }
  [[nodiscard]] std::vector<demir::Vec2> lanes_of(const demir::Task& task, const demir::WorldView& w, int k) const {
    const auto region = demir::planning::read_region(task.relinfo, "region", w.scenario());
    const auto share = demir::planning::strip(region, k, std::max(1, task.reqno()));
    return demir::control::CoverRegion::lanes(share.center, share.size, lane_width(task), margin());
  }
  // Without a robot (locations, durations) the margin is a Khepera II's radius.
  [[nodiscard]] double margin() const { return s_.margin.value_or(0.035); }
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Clean, "clean", "1.0.0",
                         "Table I clean: cover a region boustrophedon-style at a lane width; a coalition splits it into strips",
                         R"(task_types:
  clean:
    stuck_time: 10       # s; asked to move but not moving this long: failed (default 10)
    lane_width: 0.07     # m; lane spacing when the task gives none (default 0.07, the robot's diameter)
    margin: 0.035        # m; lanes kept this far from the region's border (default: the robot's radius)
    speed: 0.075         # m/s; sweeping speed assumed by estimated_duration (default 0.075)
    waypoint_tolerance: 0.01 # m; a lane end counts as passed this close: small, so lane ends get cleaned (default 0.01)
# a task of this type:
#   - id: clean_dock
#     type: clean
#     relinfo:
#       region: dock     # a zone id, or {center: [x, y], size: [w, h]} in metres (required)
#       lane_width: 0.07 # m, > 0; overrides the type's lane width (optional)
)")
