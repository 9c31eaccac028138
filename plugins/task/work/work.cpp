// work: the coalition gathers at an optional location, then works there together for a given
// time (a PSPLIB job, a cleaning or inspection task). Joint work time is counted only while
// the agent says the whole coalition is in place (ExecutionContext::coalition_in_place()).
// Bodies cannot share a point: in a world where robots collide, a member of a coalition of n is
// in place once it can get no closer within the room the n take round the location.
#include <demir/control/go_to_pose.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace {

struct WorkSpec {
  double duration{0.0};
  std::optional<demir::Vec2> location;
};

WorkSpec read(const demir::Task& task) {
  WorkSpec w;
  w.duration = task.relinfo.number("duration", 0.0, "s");
  w.location = task.relinfo.vec2("location");
  return w;
}

class WorkExecution final : public demir::TaskExecution {
 public:
  WorkExecution(WorkSpec spec, double tolerance, double heading_tolerance, double stuck_time, double settle_time)
      : spec_(std::move(spec)),
        tolerance_(tolerance),
        heading_tolerance_(heading_tolerance),
        stuck_(stuck_time),
        settled_(settle_time) {}

  demir::Progress step(demir::ExecutionContext& ctx) override {
    demir::Progress p;
    // A restored in_place was true where the saver stood; the robot resuming may be elsewhere.
    if (std::exchange(check_place_, false) && in_place_ && spec_.location && ctx.spatial())
      in_place_ = (*spec_.location - ctx.state().pose.position).norm() <= tolerance_;
    if (!in_place_) in_place_ = !spec_.location || !ctx.spatial() || drive(ctx) || settled(ctx);
    if (!in_place_) {
      // A location it cannot reach (a wall or an obstacle closer to it than the robot's radius,
      // another robot standing there): failed, so the task is re-auctioned, not waited on for ever.
      if (stuck_.update(ctx.state().pose.position, true, ctx.dt())) return p.failure("stuck on the way to the work location");
      p.detail = "going to the work location";
      return p;
    }
    ctx.command({});  // stand still while working
    p.in_place = true;
    if (!ctx.coalition_in_place()) {
      p.detail = "waiting for the coalition";
      p.fraction = fraction();
      return p;
    }
    worked_ += ctx.dt();
    // A relative epsilon, so that summing dt steps (0.05 × 20 ≠ 1.0 exactly) does not cost a tick.
    if (worked_ >= spec_.duration * (1.0 - 1e-9)) {
      p.status = demir::Progress::Status::achieved;
      p.fraction = 1.0;
      p.detail = "done";
      return p;
    }
    p.fraction = fraction();
    p.detail = "working";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter().number("worked", worked_).flag("in_place", in_place_).str();
  }
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const double worked = s.number("worked");
    const bool in_place = s.flag("in_place");
    if (!s.ok() || worked < 0.0) return false;
    // The work done so far persists whoever resumes it; being in place is checked again.
    worked_ = worked, in_place_ = in_place, check_place_ = true;
    return true;
  }

 private:
  [[nodiscard]] double fraction() const {
    return spec_.duration > 0.0 ? std::clamp(worked_ / spec_.duration, 0.0, 1.0) : 0.0;
  }

  // How far from the location a member may stand once it can get no closer: the others of its
  // coalition, n - 1 bodies in a row at worst, may stand between it and the point. Each counts
  // 3 radii (its width, and half a radius of slack for a larger body or a loose pack). Alone,
  // the tolerance: nothing of its own task stands there, so what blocks it is an obstacle.
  [[nodiscard]] double gather_radius(const demir::ExecutionContext& ctx) const {
    const auto others = static_cast<double>(std::max<std::size_t>(ctx.coalition().size(), 1) - 1);
    return tolerance_ + others * 3.0 * ctx.spec().radius;
  }

  // Within the coalition's room round the location and, driving at it, still for settle_time:
  // as close as the bodies already there let it come (only a world where robots collide gets
  // here; a robot turning on the spot is not held off, and goes on).
  bool settled(demir::ExecutionContext& ctx) {
    const auto& pos = ctx.state().pose.position;
    const bool near = (*spec_.location - pos).norm() <= gather_radius(ctx);
    if (!settled_.update(pos, near && pressing_ && ctx.coalition().size() > 1, ctx.dt())) return false;
    ctx.command({});
    return true;
  }

  // Turn toward the location, then drive straight at it; true once within tolerance. Farther
  // than the coalition's room, what the front IR sensors see is skirted (GoToPose's avoidance):
  // a teammate standing where the last task ended is in the straight line more often than not.
  bool drive(demir::ExecutionContext& ctx) {
    const auto& pose = ctx.state().pose;
    const demir::Vec2 to = *spec_.location - pose.position;
    const double dist = to.norm();
    if (dist <= tolerance_) {
      ctx.command({});
      return true;
    }
    if (dist > std::max(gather_radius(ctx), demir::control::GoToPoseOptions{}.avoid_off_radius) && sees_ahead(ctx.state())) {
      if (!avoid_) {
        demir::control::GoToPoseOptions o;
        o.max_speed = ctx.spec().max_speed;
        o.tolerance = tolerance_;
        avoid_.emplace(*spec_.location, std::nullopt, o);
      }
      ctx.command(avoid_->step(ctx.state()));
      pressing_ = false;  // farther than the room: never settled here
      return false;
    }
    const double dt = ctx.dt() > 0.0 ? ctx.dt() : 1.0;
    const double error = demir::wrap_angle(std::atan2(to.y(), to.x()) - pose.heading);
    demir::RobotCommand cmd;
    cmd.angular = error / dt;  // the world clamps it to what the body can do
    // Slow down on the last step so as not to overshoot; drive only when roughly aligned.
    if (std::abs(error) <= heading_tolerance_) cmd.linear = std::min(ctx.spec().max_speed, dist / dt) * std::cos(error);
    pressing_ = cmd.linear > 0.0;
    ctx.command(cmd);
    return false;
  }

  // Something within IR range in the front half (worlds without proximity sensing see nothing).
  [[nodiscard]] static bool sees_ahead(const demir::RobotState& s) {
    const double range = demir::control::GoToPoseOptions{}.avoid_range;
    for (std::size_t k = 0; k < s.proximity.size() && k < s.proximity_angles.size(); ++k)
      if (std::abs(demir::wrap_angle(s.proximity_angles[k])) <= M_PI / 2 + 1e-3 && s.proximity[k] < range) return true;
    return false;
  }

  WorkSpec spec_;
  double tolerance_;
  double heading_tolerance_;
  bool in_place_{false};
  bool check_place_{false};  // restored: in_place_ is the saver's
  demir::planning::StuckMonitor stuck_;
  demir::planning::StuckMonitor settled_;  // still within the coalition's room, driving at it
  bool pressing_{false};                   // the last command drove forward at the location
  std::optional<demir::control::GoToPose> avoid_;  // steering round what the IR sees
  double worked_{0.0};
};

class Work final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Work(params); }
  explicit Work(const demir::Params& params) {
    params.allow({"tolerance", "heading_tolerance", "stuck_time", "settle_time"});
    tolerance_ = params.number("tolerance", 0.02, "m");
    heading_tolerance_ = params.number("heading_tolerance", 0.05, "rad");
    stuck_time_ = params.number("stuck_time", 10.0, "s");
    settle_time_ = params.number("settle_time", 1.0, "s");
    if (tolerance_ <= 0.0) params.fail("tolerance", "must be > 0 m");
    if (!(stuck_time_ > 0.0)) params.fail("stuck_time", "must be > 0 s");
    if (!(settle_time_ > 0.0)) params.fail("settle_time", "must be > 0 s");
    if (heading_tolerance_ <= 0.0 || heading_tolerance_ >= M_PI / 2)
      params.fail("heading_tolerance", "must be in (0, pi/2) rad");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    const auto& r = task.relinfo;
    r.allow({"duration", "location"});
    (void)r.required_number("duration", "s");
    if (r.has("location")) {
      const demir::Vec2 at = r.required_vec2("location");
      if (at.x() < 0.0 || at.y() < 0.0 || at.x() > scenario.arena.x() || at.y() > scenario.arena.y()) {
        std::ostringstream msg;
        msg << "location [" << at.x() << ", " << at.y() << "] m is outside the arena [0, " << scenario.arena.x()
            << "] x [0, " << scenario.arena.y() << "]";
        r.fail("location", msg.str());
      }
    }
  }

  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  // Nothing: without space the location is ignored and the work takes its duration.
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }

  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task,
                                                          const demir::WorldView& world) const override {
    return world.spatial() ? read(task).location : std::nullopt;
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task,
                                                          const demir::WorldView& world) const override {
    return start_location(task, world);
  }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView&) const override {
    return read(task).duration;
  }

  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task,
                                                            demir::ExecutionContext&) const override {
    return std::make_unique<WorkExecution>(read(task), tolerance_, heading_tolerance_, stuck_time_, settle_time_);
  }

 private:
  double tolerance_{0.02};
  double heading_tolerance_{0.05};
  double stuck_time_{10.0};
  double settle_time_{1.0};
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Work, "work", "1.0.0",
                         "Gather at an optional location, then work there together for a duration",
                         R"(task_types:
  work:
    tolerance: 0.02          # m; a robot is at the location when this close (default 0.02)
    heading_tolerance: 0.05  # rad; drives forward only when aimed this well (default 0.05)
    stuck_time: 10           # s; on the way but within 1 cm of one spot this long: failed (default 10)
    settle_time: 1           # s; a coalition member this still near the location, blocked by the others there: in place (default 1)
# a task of this type:
#   - id: j2
#     type: work
#     slots: [{capabilities: [R1], count: 4}]
#     relinfo:
#       duration: 8          # s of joint work once the coalition is in place (required, >= 0)
#       location: [1.0, 2.0] # m, inside the arena; where to gather (optional; ignored without space)
)")
