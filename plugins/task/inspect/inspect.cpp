// inspect: go with a camera to a point (`location`) or the centre of a region (`region`, a zone
// id or {center, size}) and dwell there for `dwell` s, standing still, while the coalition is in
// place. Needs a camera. Fails when the robot is stuck on the way.
#include <demir/control/go_to_pose.hpp>
#include <demir/planning/region.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <sstream>
#include <utility>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{10.0};
  double tolerance{0.03};
};

demir::Vec2 spot(const demir::Task& task, const demir::Scenario& s) {
  if (task.relinfo.has("location")) return task.relinfo.required_vec2("location");
  return demir::planning::read_region(task.relinfo, "region", s).center;
}

class InspectExecution final : public demir::TaskExecution {
 public:
  InspectExecution(const demir::Task& task, demir::ExecutionContext& ctx, const Settings& s)
      : dwell_(task.relinfo.number("dwell", 0.0, "s")), stuck_(s.stuck_time) {
    demir::control::GoToPoseOptions o;
    o.max_speed = ctx.spec().max_speed;
    o.tolerance = s.tolerance;
    go_.emplace(spot(task, ctx.scenario()), std::nullopt, o);
  }

  Progress step(demir::ExecutionContext& ctx) override {
    Progress p;
    const auto& st = ctx.state();
    // A restored in_place was the saver's, who may be another robot standing elsewhere: the
    // approach below checks it again (and is done at once where the saver stood).
    if (std::exchange(recheck_place_, false)) in_place_ = false;
    if (!in_place_ && ctx.spatial()) {
      const auto cmd = go_->step(st);
      if (!go_->done()) {
        ctx.command(cmd);
        if (stuck_.update(st.pose.position, true, ctx.dt()))
          return p.failure("stuck on the way to the inspection spot");
        p.detail = "going to the inspection spot";
        return p;
      }
    }
    in_place_ = true;
    p.in_place = true;
    ctx.command({});  // a steady camera
    if (!ctx.coalition_in_place()) {
      p.detail = "waiting for the coalition";
      p.fraction = fraction();
      return p;
    }
    dwelled_ += ctx.dt();
    if (dwelled_ >= dwell_ * (1.0 - 1e-9)) {  // relative epsilon: summed dt steps are inexact
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.detail = "inspected";
      return p;
    }
    p.fraction = fraction();
    p.detail = "inspecting";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter().flag("in_place", in_place_).number("dwelled", dwelled_).str();
  }
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const bool in_place = s.flag("in_place");
    const double dwelled = s.number("dwelled");
    if (!s.ok() || dwelled < 0.0) return false;
    in_place_ = in_place, dwelled_ = dwelled, recheck_place_ = true;
    return true;
  }

 private:
  [[nodiscard]] double fraction() const { return dwell_ > 0.0 ? std::clamp(dwelled_ / dwell_, 0.0, 0.99) : 0.0; }

  double dwell_;
  demir::planning::StuckMonitor stuck_;
  std::optional<demir::control::GoToPose> go_;
  bool in_place_{false};
  bool recheck_place_{false};  // restored: in_place_ is the saver's
  double dwelled_{0.0};
};

class Inspect final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Inspect(params); }
  explicit Inspect(const demir::Params& params) {
    params.allow({"stuck_time", "tolerance"});
    s_.stuck_time = params.number("stuck_time", 10.0, "s");
    s_.tolerance = params.number("tolerance", 0.03, "m");
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
    if (!(s_.tolerance > 0.0)) params.fail("tolerance", "'tolerance': must be > 0 m");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    const auto& r = task.relinfo;
    r.allow({"region", "location", "dwell"});
    (void)r.required_number("dwell", "s");
    if (r.has("location") == r.has("region"))
      r.fail("inspect needs exactly one of 'region' (a zone id or {center, size}) and 'location' ([x, y] m)");
    if (r.has("region")) {
      (void)demir::planning::read_region(r, "region", scenario);
    } else {
      const demir::Vec2 at = r.required_vec2("location");
      if (at.x() < 0.0 || at.y() < 0.0 || at.x() > scenario.arena.x() || at.y() > scenario.arena.y()) {
        std::ostringstream msg;
        msg << "'location': [" << at.x() << ", " << at.y() << "] m is outside the arena [0, " << scenario.arena.x()
            << "] x [0, " << scenario.arena.y() << "]";
        r.fail("location", msg.str());
      }
    }
  }
  [[nodiscard]] std::vector<std::string> required_capabilities() const override { return {"camera"}; }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-reach"; }
  // The camera is the robots' capability (required_capabilities), not the world's detections.
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return std::nullopt;
    return spot(task, w.scenario());
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task, const demir::WorldView& w) const override {
    return start_location(task, w);
  }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView&) const override {
    return task.relinfo.number("dwell", 0.0, "s");
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<InspectExecution>(task, ctx, s_);
  }

 private:
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Inspect, "inspect", "1.0.0",
                         "Inspect: go with a camera to a point or a region's centre and dwell there (needs a camera)",
                         R"(task_types:
  inspect:
    stuck_time: 10       # s; asked to move but not moving this long: failed (default 10)
    tolerance: 0.03      # m; the robot is at the spot when this close (default 0.03)
# a task of this type:
#   - id: inspect_dock
#     type: inspect
#     slots: [{capabilities: [camera], count: 1}]
#     relinfo:
#       region: dock         # a zone id or {center: [x, y], size: [w, h]}; or instead:
#       # location: [1, 2]   # m, inside the arena (exactly one of region/location)
#       dwell: 5             # s >= 0 of standing still with the camera (required)
)")
