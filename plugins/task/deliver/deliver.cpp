// deliver (Table I: Deliver): carry an item to a zone or a point. Needs a gripper. A robot that
// does not hold the item yet picks it up first (the same approach-and-grip as `pickup`), then
// drives to the target and releases the item once the item itself is inside the zone (or within
// `tolerance` of the point). Achieved when the released item lies there. Fails when the item is
// lost (removed, or dropped on the way), the robot is stuck, or it cannot grip.
#include <demir/control/go_to_pose.hpp>
#include <demir/control/placement.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/planning/grip_sequence.hpp>
#include <demir/planning/object_tracker.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/planning/target.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{10.0};
  double approach_gap{0.01};
  int grip_attempts{20};
  demir::planning::ItemSearchOptions search;
  double speed{0.075};
  double tolerance{0.05};
};

class DeliverExecution final : public demir::TaskExecution {
 public:
  DeliverExecution(const demir::Task& task, demir::ExecutionContext& ctx, const Settings& s)
      : object_(task.relinfo.string("object", "")),
        target_(demir::planning::read_target(task.relinfo, "target", ctx.scenario())),
        tolerance_(task.relinfo.number("tolerance", s.tolerance, "m")),
        grip_(object_, item_radius(ctx, object_), drive(ctx), s.approach_gap, s.grip_attempts, s.search),
        stuck_(s.stuck_time, 0.03),  // 3 cm: a robot crawling at 1 mm/s behind what it pushes is stuck too
        tracker_(object_),
        item_radius_(item_radius(ctx, object_)) {
    auto o = drive(ctx);
    o.tolerance = 0.01;
    go_.emplace(target_.point, std::nullopt, o);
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
    // A held item rides in the gripper, just ahead: the belief (camera-only) would not follow it.
    if (st.held == object_) {
      const demir::Vec2 h{std::cos(st.pose.heading), std::sin(st.pose.heading)};
      tracker_.infer({st.pose.position + h * (ctx.spec().radius + item_radius_), st.pose.heading});
    }
    const auto item = tracker_.update(ctx);
    if (!item) return p.failure("object '" + object_ + "' is lost");
    p.in_place = arrived_;
    if (phase_ == Phase::released) {
      if (st.held.empty() && target_.reached(item->position, tolerance_)) {
        p.status = Progress::Status::achieved;
        p.fraction = 1.0;
        p.detail = "delivered '" + object_ + "'";
        return p;
      }
      if (!st.held.empty()) {  // the release has not taken effect yet
        release(ctx);
        return p;
      }
      phase_ = Phase::grip;  // it fell outside: fetch it again
    }
    if (!ctx.coalition_in_place() && arrived_) {
      ctx.command({});
      p.detail = "waiting for the coalition";
      return p;
    }
    if (phase_ == Phase::carry && st.held != object_) {
      if (!st.held.empty()) return p.failure("holding another object '" + st.held + "'");
      phase_ = Phase::grip;  // dropped on the way: pick it up again
    }
    if (phase_ == Phase::grip) {
      std::string why;
      const auto r = grip_.step(ctx, item->position, why);
      using R = demir::planning::GripSequence::Result;
      if (r == R::failed) return p.failure(why);
      if (r == R::gripping || r == R::held) arrived_ = true;
      p.in_place = arrived_;
      if (r == R::held) {
        phase_ = Phase::carry;
        carry_start_ = demir::distance(item->position, target_.point);
      } else {
        if (stuck_.update(st.pose.position, r == R::approaching || r == R::searching, ctx.dt()))
          return p.failure("stuck while approaching '" + object_ + "'");
        p.detail = r == R::searching ? "searching for '" + object_ + "'" : "fetching '" + object_ + "'";
        return p;
      }
    }
    // Carrying: the item leads the robot, so it is the item that must arrive.
    if (target_.reached(item->position, inner_tolerance())) {
      phase_ = Phase::released;
      release(ctx);
      p.fraction = 0.99;
      p.detail = "releasing '" + object_ + "'";
      return p;
    }
    const auto cmd = go_->step(st);
    ctx.command(cmd);
    if (go_->done()) go_->retarget(target_.point);  // at the point yet the item is not: keep nudging
    if (stuck_.update(st.pose.position, true, ctx.dt())) return p.failure("stuck while carrying '" + object_ + "'");
    const double left = demir::distance(item->position, target_.point);
    p.fraction = carry_start_ > 0.0 ? std::clamp(0.1 + 0.89 * (1.0 - left / carry_start_), 0.1, 0.99) : 0.5;
    p.detail = "carrying '" + object_ + "' to " + (target_.zone.empty() ? std::string("the target point") : "'" + target_.zone + "'");
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter()
        .count("phase", static_cast<int>(phase_))
        .flag("arrived", arrived_)
        .count("grip_attempts", grip_.attempts())
        .flag("searching", grip_.searching())
        .count("candidates", grip_.candidates_tried())
        .str();
  }
  // As pickup: a state saved mid-search is refused (the spiral is not saved). In the carry phase
  // the item is in the gripper, where the world left it, so carrying simply goes on.
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const long phase = s.count("phase");
    const bool arrived = s.flag("arrived");
    const long attempts = s.count("grip_attempts");
    const bool searching = s.flag("searching");
    const long candidates = s.count("candidates");
    if (!s.ok() || phase > static_cast<long>(Phase::released) || searching || candidates != 0 || attempts > 1'000'000)
      return false;
    phase_ = static_cast<Phase>(phase);
    arrived_ = arrived;
    grip_.resume(static_cast<int>(attempts));
    return true;
  }

 private:
  enum class Phase { grip, carry, released };

  // Released well inside a zone, so that the item stays inside once let go.
  [[nodiscard]] double inner_tolerance() const { return tolerance_; }
  static void release(demir::ExecutionContext& ctx) {
    demir::RobotCommand c;
    c.grip = demir::RobotCommand::Grip::release;
    ctx.command(c);
  }
  static double item_radius(const demir::ExecutionContext& ctx, const std::string& id) {
    const auto* o = ctx.scenario().object(id);
    return o ? demir::control::footprint_radius(*o) : 0.02;
  }
  static demir::control::GoToPoseOptions drive(const demir::ExecutionContext& ctx) {
    demir::control::GoToPoseOptions o;
    o.max_speed = ctx.spec().max_speed;
    return o;
  }

  std::string object_;
  demir::planning::Target target_;
  double tolerance_;
  demir::planning::GripSequence grip_;
  demir::planning::StuckMonitor stuck_;
  demir::planning::ObjectTracker tracker_;
  double item_radius_;
  std::optional<demir::control::GoToPose> go_;
  Phase phase_{Phase::grip};
  bool arrived_{false};
  double carry_start_{0.0};
};

class Deliver final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Deliver(params); }
  explicit Deliver(const demir::Params& params) {
    params.allow({"stuck_time", "approach_gap", "grip_attempts", "search_radius", "search_candidates", "speed", "tolerance"});
    s_.stuck_time = params.number("stuck_time", 10.0, "s");
    s_.approach_gap = params.number("approach_gap", 0.01, "m");
    s_.speed = params.number("speed", 0.075, "m/s");
    s_.tolerance = params.number("tolerance", 0.05, "m");
    const long n = params.integer("grip_attempts", 20);
    if (n < 1 || n > 10000) params.fail("grip_attempts", "'grip_attempts': must be in 1..10000");
    s_.grip_attempts = static_cast<int>(n);
    s_.search.radius = params.number("search_radius", 1.0, "m");
    if (!(s_.search.radius >= 0.0 && s_.search.radius <= 10.0)) params.fail("search_radius", "'search_radius': must be in 0..10 m");
    const long c = params.integer("search_candidates", 30);
    if (c < 0 || c > 10000) params.fail("search_candidates", "'search_candidates': must be in 0..10000");
    s_.search.max_candidates = static_cast<int>(c);
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
    if (!(s_.speed > 0.0)) params.fail("speed", "'speed': must be > 0 m/s");
    if (!(s_.tolerance > 0.0)) params.fail("tolerance", "'tolerance': must be > 0 m");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    const auto& r = task.relinfo;
    r.allow({"object", "target", "tolerance"});
    (void)demir::planning::read_object(r, "object", scenario, {"item"});
    (void)demir::planning::read_target(r, "target", scenario);
    if (r.has("tolerance") && !(r.number("tolerance", 0.0, "m") > 0.0)) r.fail("tolerance", "'tolerance': must be > 0 m");
  }
  [[nodiscard]] std::vector<std::string> required_capabilities() const override { return {"gripper"}; }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-transport"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true, .gripper = true}; }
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
  // The gripper must be free, or already hold this task's item (a robot left holding it).
  [[nodiscard]] bool can_begin(const demir::Task& task, const demir::RobotState& robot) const override {
    return robot.held.empty() || robot.held == task.relinfo.string("object", "");
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<DeliverExecution>(task, ctx, s_);
  }

 private:
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Deliver, "deliver", "1.0.0",
                         "Table I deliver: carry an item (picking it up first if needed) to a zone or point (needs a gripper)",
                         R"(task_types:
  deliver:
    stuck_time: 10       # s; asked to move but not moving this long: failed (default 10)
    approach_gap: 0.01   # m; gap left between the robot's rim and the item before gripping (default 0.01)
    grip_attempts: 20    # ticks of closing the gripper at one spot before looking elsewhere (default 20)
    search_radius: 1.0   # m; an item not within reach where believed is searched for by IR this far around (default 1.0; 0: no search)
    search_candidates: 30  # IR returns tried with the gripper before the search gives up (default 30)
    speed: 0.075         # m/s; carrying speed assumed by estimated_duration (default 0.075)
    tolerance: 0.05      # m; a point target is reached when the item is this close (default 0.05)
# a task of this type:
#   - id: deliver_a
#     type: deliver
#     slots: [{capabilities: [gripper], count: 1}]
#     relinfo:
#       object: item_a   # id of a scenario object of kind 'item' (required)
#       target: dock     # a zone id, or [x, y] in metres inside the arena (required)
#       tolerance: 0.05  # m; overrides the type's tolerance for a point target (optional)
)")
