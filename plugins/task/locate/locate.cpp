// locate (Table I: Locate): find an object by driving to where it is believed to be, following
// the belief as it changes, until the robot detects it — its camera sees it, or the robot is
// within `detect_range` of its rim. Fails when the object is believed gone or the robot is stuck.
#include <demir/control/go_to_pose.hpp>
#include <demir/control/placement.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/planning/target.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{10.0};
  double detect_range{0.05};
};

class LocateExecution final : public demir::TaskExecution {
 public:
  LocateExecution(const demir::Task& task, const demir::ExecutionContext& ctx, const Settings& s)
      : object_(task.relinfo.string("object", "")), s_(s), stuck_(s.stuck_time) {
    const auto* o = ctx.scenario().object(object_);
    radius_ = o ? demir::control::footprint_radius(*o) : 0.0;
    opt_.max_speed = ctx.spec().max_speed;
    opt_.tolerance = 0.01;
  }

  Progress step(demir::ExecutionContext& ctx) override {
    Progress p;
    const auto& st = ctx.state();
    const bool seen = std::any_of(st.seen.begin(), st.seen.end(), [&](const demir::Detection& d) { return d.object == object_; });
    const auto pose = ctx.object_pose(object_);
    if (!pose && !seen) {
      p.status = Progress::Status::failed;
      p.detail = "object '" + object_ + "' is lost";
      return p;
    }
    const double d = pose ? demir::distance(st.pose.position, pose->position) : 0.0;
    if (!start_) start_ = d;
    const double reach = ctx.spec().radius + radius_ + s_.detect_range;
    if (seen || !ctx.spatial() || d <= reach) {
      ctx.command({});
      found_ = true;
      p.status = Progress::Status::achieved;
      p.in_place = true;
      p.fraction = 1.0;
      p.detail = seen ? "seen '" + object_ + "'" : "reached '" + object_ + "'";
      return p;
    }
    if (!go_) go_.emplace(pose->position, std::nullopt, opt_);
    else go_->retarget(pose->position);
    const auto cmd = go_->step(st);
    ctx.command(cmd);
    if (stuck_.update(st.pose.position, true, ctx.dt())) {
      p.status = Progress::Status::failed;
      p.detail = "stuck while looking for '" + object_ + "'";
      return p;
    }
    p.fraction = *start_ > reach ? std::clamp((*start_ - d) / (*start_ - reach), 0.0, 0.99) : 0.0;
    p.detail = "going to where '" + object_ + "' is believed to be";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter().flag("found", found_).number("start_distance", start_.value_or(-1.0)).str();
  }
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const bool found = s.flag("found");
    const double start = s.number("start_distance");
    if (!s.ok() || (start < 0.0 && start != -1.0)) return false;
    found_ = found;
    start_ = start == -1.0 ? std::nullopt : std::optional<double>(start);
    return true;
  }

 private:
  std::string object_;
  Settings s_;
  demir::planning::StuckMonitor stuck_;
  double radius_{0.0};
  demir::control::GoToPoseOptions opt_;
  std::optional<demir::control::GoToPose> go_;
  std::optional<double> start_;
  bool found_{false};
};

class Locate final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Locate(params); }
  explicit Locate(const demir::Params& params) {
    params.allow({"stuck_time", "detect_range"});
    s_.stuck_time = params.number("stuck_time", 10.0, "s");
    s_.detect_range = params.number("detect_range", 0.05, "m");
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    task.relinfo.allow({"object"});
    (void)demir::planning::read_object(task.relinfo, "object", scenario);
  }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-reach"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return std::nullopt;
    const auto p = w.object_pose(task.relinfo.string("object", ""));
    return p ? std::optional<demir::Vec2>(p->position) : std::nullopt;
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task, const demir::WorldView& w) const override {
    return start_location(task, w);
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<LocateExecution>(task, ctx, s_);
  }

 private:
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Locate, "locate", "1.0.0", "Table I locate: drive to an object's believed location until it is detected",
                         R"(task_types:
  locate:
    stuck_time: 10       # s; asked to move but not moving this long: failed (default 10)
    detect_range: 0.05   # m; rim-to-rim distance at which the object counts as found (default 0.05)
# a task of this type:
#   - id: find_a
#     type: locate
#     relinfo:
#       object: item_a   # id of a scenario object (required)
)")
