// push (Table I: Push): push a box to a zone or point, alone or as a coalition. Each member
// gets behind the box on its own lane (members side by side, in coalition order), reports
// in_place there, and pushes only while the whole coalition is in place. When the box has not
// moved `stall_distance` in `stall_time` s of joint pushing, the coalition is too weak: progress
// says reqno_needed = reqno + 1 (and keeps saying it while the box stays put). Fails when the box
// is lost or a robot is stuck on its way behind the box.
#include <demir/control/placement.hpp>
#include <demir/control/push_object.hpp>
#include <demir/planning/object_tracker.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/planning/target.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{20.0};
  double stall_time{5.0};
  double stall_distance{0.01};
  double tolerance{0.05};
  double speed{0.05};
  double lane_gap{0.02};
};

// Half the box's extent along `dir` (world frame), for a box of `size` turned by `heading`.
double half_extent(const demir::WorldObject& o, double heading, const demir::Vec2& dir) {
  if (demir::control::is_round(o)) return o.size.x() / 2;
  const double c = std::cos(heading), s = std::sin(heading);
  const double along_x = std::abs(dir.x() * c + dir.y() * s), along_y = std::abs(-dir.x() * s + dir.y() * c);
  return along_x * o.size.x() / 2 + along_y * o.size.y() / 2;
}

// Pressed against something ahead: a front IR sensor reads (almost) nothing between the rims.
bool touching(const demir::RobotState& s) {
  for (std::size_t k = 0; k < s.proximity.size() && k < s.proximity_angles.size(); ++k)
    if (std::abs(demir::wrap_angle(s.proximity_angles[k])) < 0.4 && s.proximity[k] < 0.02) return true;
  return false;
}

class PushExecution final : public demir::TaskExecution {
 public:
  PushExecution(const demir::Task& task, demir::ExecutionContext& ctx, const Settings& s)
      : object_(task.relinfo.string("object", "")),
        target_(demir::planning::read_target(task.relinfo, "target", ctx.scenario())),
        tolerance_(task.relinfo.number("tolerance", s.tolerance, "m")),
        s_(s),
        stuck_(s.stuck_time),
        tracker_(object_) {
    const auto* decl = ctx.scenario().object(object_);
    const auto pose = ctx.object_pose(object_);
    options_.robot_radius = ctx.spec().radius;
    options_.drive.max_speed = ctx.spec().max_speed;
    options_.tolerance = tolerance_;
    if (decl && pose) {
      const demir::Vec2 to = target_.point - pose->position;
      const demir::Vec2 dir = to.norm() > 1e-9 ? demir::Vec2(to.normalized()) : demir::Vec2(1.0, 0.0);
      options_.object_half = half_extent(*decl, pose->heading, dir);
    }
    contact_ = options_.robot_radius + options_.object_half;
    take_lane(ctx);
  }

  Progress step(demir::ExecutionContext& ctx) override {
    Progress p;
    if (!ctx.spatial()) {
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.in_place = true;
      return p;
    }
    const auto box = tracker_.update(ctx);
    if (!box) return p.failure("object '" + object_ + "' is lost");
    const double left = demir::distance(box->position, target_.point);
    if (!start_) start_ = left;
    if (target_.reached(box->position, tolerance_)) {
      ctx.command({});
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.in_place = true;
      p.detail = "'" + object_ + "' is at the target";
      return p;
    }
    p.fraction = *start_ > 0.0 ? std::clamp(1.0 - left / *start_, 0.0, 0.99) : 0.0;
    // The coalition grew or shrank (reqno rose, a member was lost): the lanes are recut, or a
    // kept member would push on its old lane across a newcomer's.
    if (ctx.coalition() != coalition_) take_lane(ctx), in_place_ = false;
    push_->observe(*box);
    const auto& st = ctx.state();
    // A restored in_place was the saver's, who may be another robot standing elsewhere: the
    // approach below checks it again (and is done at once where the saver stood).
    if (std::exchange(recheck_place_, false)) in_place_ = false;
    if (!in_place_) {
      const auto cmd = push_->step(st);
      if (push_->phase() == demir::control::PushObject::Phase::push) {
        in_place_ = true;  // behind the box, facing the target
      } else {
        ctx.command(cmd);
        if (stuck_.update(st.pose.position, true, ctx.dt()))
          return p.failure("stuck while getting behind '" + object_ + "'");
        p.detail = "getting behind '" + object_ + "'";
        return p;
      }
    }
    p.in_place = true;
    if (!ctx.coalition_in_place()) {
      ctx.command({});
      reset_stall(*box);
      p.detail = "waiting for the coalition behind '" + object_ + "'";
      return p;
    }
    ctx.command(push_->step(st));
    // Without a camera the robot's belief never sees the box move; while pressed against it, the
    // box is where the bumper is: just ahead, this robot's lane off its centre.
    if (touching(st)) {
      const demir::Vec2 h{std::cos(st.pose.heading), std::sin(st.pose.heading)};
      const demir::Vec2 left{-h.y(), h.x()};
      tracker_.infer({st.pose.position + h * contact_ - left * lane_, box->heading});
    }
    // Stall watch over joint pushing only: approach and waiting do not count.
    if (!anchor_ || demir::distance(box->position, *anchor_) > s_.stall_distance) reset_stall(*box);
    else pushed_still_ += ctx.dt();
    if (pushed_still_ >= s_.stall_time) {
      // One more than the coalition now has: a member that joined for a raised reqno asks for
      // the same as the members kept from before, not for one more than its own start saw.
      p.reqno_needed = ctx.task().reqno() + 1;
      p.detail = "'" + object_ + "' does not move: needs more robots";
      return p;
    }
    p.detail = "pushing '" + object_ + "'";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter().flag("in_place", in_place_).number("still", pushed_still_).str();
  }
  // The stall watch restarts from where the box is now (its anchor is not saved).
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const bool in_place = s.flag("in_place");
    const double still = s.number("still");
    if (!s.ok() || still < 0.0) return false;
    in_place_ = in_place, pushed_still_ = still, recheck_place_ = true;
    return true;
  }

 private:
  void reset_stall(const demir::Pose2& box) {
    anchor_ = box.position;
    pushed_still_ = 0.0;
  }

  std::string object_;
  demir::planning::Target target_;
  double tolerance_;
  Settings s_;
  demir::planning::StuckMonitor stuck_;
  demir::planning::ObjectTracker tracker_;
  // Members side by side, centred on the push line, in the coalition's (sorted) order.
  void take_lane(const demir::ExecutionContext& ctx) {
    coalition_ = ctx.coalition();
    const auto me = std::find(coalition_.begin(), coalition_.end(), ctx.self());
    const int n = std::max<int>(1, static_cast<int>(coalition_.size()));
    const int k = me == coalition_.end() ? 0 : static_cast<int>(me - coalition_.begin());
    options_.lane = (k - (n - 1) / 2.0) * (2.0 * ctx.spec().radius + s_.lane_gap);
    lane_ = options_.lane;
    push_.emplace(target_.point, options_);
    // The stall watch judges this coalition: what a smaller one did not move says nothing of it.
    anchor_.reset();
    pushed_still_ = 0.0;
  }

  demir::control::PushOptions options_;
  std::vector<std::string> coalition_;  // the lanes were cut for it
  double lane_{0.0};
  double contact_{0.0};
  std::optional<demir::control::PushObject> push_;
  std::optional<double> start_;
  std::optional<demir::Vec2> anchor_;
  double pushed_still_{0.0};
  bool in_place_{false};
  bool recheck_place_{false};  // restored: in_place_ is the saver's
};

class Push final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Push(params); }
  explicit Push(const demir::Params& params) {
    params.allow({"stuck_time", "stall_time", "stall_distance", "tolerance", "speed", "lane_gap"});
    s_.stuck_time = params.number("stuck_time", 20.0, "s");
    s_.stall_time = params.number("stall_time", 5.0, "s");
    s_.stall_distance = params.number("stall_distance", 0.01, "m");
    s_.tolerance = params.number("tolerance", 0.05, "m");
    s_.speed = params.number("speed", 0.05, "m/s");
    s_.lane_gap = params.number("lane_gap", 0.02, "m");
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
    if (!(s_.stall_time > 0.0)) params.fail("stall_time", "'stall_time': must be > 0 s");
    if (!(s_.tolerance > 0.0)) params.fail("tolerance", "'tolerance': must be > 0 m");
    if (!(s_.speed > 0.0)) params.fail("speed", "'speed': must be > 0 m/s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    const auto& r = task.relinfo;
    r.allow({"object", "target", "tolerance"});
    (void)demir::planning::read_object(r, "object", scenario, {"box", "item"});
    (void)demir::planning::read_target(r, "target", scenario);
    if (r.has("tolerance") && !(r.number("tolerance", 0.0, "m") > 0.0)) r.fail("tolerance", "'tolerance': must be > 0 m");
  }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-transport"; }
  // Proximity: a robot without a camera follows the box it pushes by its front IR sensors.
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true, .proximity = true, .pushing = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task, const demir::WorldView& w) const override {
    return demir::planning::object_start(task.relinfo, "object", w);
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task, const demir::WorldView& w) const override {
    return demir::planning::target_end(task.relinfo, "target", w);
  }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView& w) const override {
    const auto from = start_location(task, w), to = final_location(task, w);
    return from && to ? demir::distance(*from, *to) / s_.speed : 0.0;
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<PushExecution>(task, ctx, s_);
  }

 private:
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Push, "push", "1.0.0",
                         "Table I push: push a box to a zone or point, side by side as a coalition; a box that does not move asks for one more robot",
                         R"(task_types:
  push:
    stuck_time: 20        # s; asked to move but not moving this long on the way behind the box: failed (default 20)
    stall_time: 5         # s of joint pushing without the box moving before asking for reqno + 1 (default 5)
    stall_distance: 0.01  # m; the box counts as moving once it has moved this far (default 0.01)
    tolerance: 0.05       # m; a point target is reached when the box centre is this close (default 0.05)
    speed: 0.05           # m/s; pushing speed assumed by estimated_duration (default 0.05)
    lane_gap: 0.02        # m; gap between coalition members pushing side by side (default 0.02)
# a task of this type:
#   - id: push_heavy
#     type: push
#     slots: [{capabilities: [push], count: 2}]
#     relinfo:
#       object: heavy     # id of a scenario object of kind 'box' or 'item' (required)
#       target: [4.0, 2.5] # a zone id, or [x, y] in metres inside the arena (required)
#       tolerance: 0.05   # m; overrides the type's tolerance for a point target (optional)
)")
