// pickup (Table I: Pick-up): reach an item and grip it. Needs a gripper. The robot drives to a
// point just short of the item, faces it and closes the gripper; achieved once the world says
// the item is held. Fails when the item is lost (removed, or no longer believed anywhere), the
// robot is stuck, or the grip keeps failing.
#include <demir/control/placement.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/planning/grip_sequence.hpp>
#include <demir/planning/stuck_monitor.hpp>
#include <demir/planning/target.hpp>
#include <demir/sdk/register.hpp>

namespace {

using demir::Progress;

struct Settings {
  double stuck_time{10.0};
  double approach_gap{0.01};
  int grip_attempts{20};
  demir::planning::ItemSearchOptions search;
  double grip_time{1.0};
};

class PickupExecution final : public demir::TaskExecution {
 public:
  PickupExecution(const demir::Task& task, demir::ExecutionContext& ctx, const Settings& s)
      : object_(task.relinfo.string("object", "")),
        grip_(object_, item_radius(ctx, object_), drive(ctx), s.approach_gap, s.grip_attempts, s.search),
        stuck_(s.stuck_time, 0.03) {}  // 3 cm: crawling at 1 mm/s is stuck too

  Progress step(demir::ExecutionContext& ctx) override {
    Progress p;
    if (!ctx.spatial()) {  // nothing to drive to: done at once
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.in_place = true;
      return p;
    }
    const auto item = ctx.object_pose(object_);
    if (item && !start_) start_ = demir::distance(ctx.state().pose.position, item->position);
    if (!ctx.coalition_in_place() && arrived_) {
      ctx.command({});
      p.in_place = true;
      p.detail = "waiting for the coalition";
      return p;
    }
    std::string why;
    const auto r = grip_.step(ctx, item ? std::optional<demir::Vec2>(item->position) : std::nullopt, why);
    using R = demir::planning::GripSequence::Result;
    if (r == R::failed) return p.failure(why);
    if (r == R::gripping || r == R::held) arrived_ = true;
    p.in_place = arrived_;
    if (r == R::held) {
      p.status = Progress::Status::achieved;
      p.fraction = 1.0;
      p.detail = "holding '" + object_ + "'";
      return p;
    }
    const bool moving = r == R::approaching || r == R::searching;
    if (stuck_.update(ctx.state().pose.position, moving, ctx.dt())) return p.failure("stuck while approaching '" + object_ + "'");
    if (item && start_ && *start_ > 0.0)
      p.fraction = std::clamp(0.9 * (1.0 - demir::distance(ctx.state().pose.position, item->position) / *start_), 0.0, 0.9);
    p.detail = r == R::approaching ? "approaching '" + object_ + "'"
               : r == R::searching ? "searching for '" + object_ + "'"
                                   : "gripping '" + object_ + "'";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    return demir::SavedStateWriter()
        .flag("arrived", arrived_)
        .count("grip_attempts", grip_.attempts())
        .flag("searching", grip_.searching())
        .count("candidates", grip_.candidates_tried())
        .str();
  }
  // A state saved in the middle of a search is refused: the search's spiral is not saved, so a
  // resumed member starts afresh rather than pretend to continue it.
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const bool arrived = s.flag("arrived");
    const long attempts = s.count("grip_attempts");
    const bool searching = s.flag("searching");
    const long candidates = s.count("candidates");
    if (!s.ok() || searching || candidates != 0 || attempts > 1'000'000) return false;
    arrived_ = arrived;
    grip_.resume(static_cast<int>(attempts));
    return true;
  }

 private:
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
  demir::planning::GripSequence grip_;
  demir::planning::StuckMonitor stuck_;
  std::optional<double> start_;
  bool arrived_{false};
};

class Pickup final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Pickup(params); }
  explicit Pickup(const demir::Params& params) {
    params.allow({"stuck_time", "approach_gap", "grip_attempts", "search_radius", "search_candidates", "grip_time"});
    s_.stuck_time = params.number("stuck_time", 10.0, "s");
    s_.approach_gap = params.number("approach_gap", 0.01, "m");
    s_.grip_time = params.number("grip_time", 1.0, "s");
    const long n = params.integer("grip_attempts", 20);
    if (n < 1 || n > 10000) params.fail("grip_attempts", "'grip_attempts': must be in 1..10000");
    s_.grip_attempts = static_cast<int>(n);
    s_.search.radius = params.number("search_radius", 1.0, "m");
    if (!(s_.search.radius >= 0.0 && s_.search.radius <= 10.0)) params.fail("search_radius", "'search_radius': must be in 0..10 m");
    const long c = params.integer("search_candidates", 30);
    if (c < 0 || c > 10000) params.fail("search_candidates", "'search_candidates': must be in 0..10000");
    s_.search.max_candidates = static_cast<int>(c);
    if (!(s_.stuck_time > 0.0)) params.fail("stuck_time", "'stuck_time': must be > 0 s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    task.relinfo.allow({"object"});
    (void)demir::planning::read_object(task.relinfo, "object", scenario, {"item"});
  }
  [[nodiscard]] std::vector<std::string> required_capabilities() const override { return {"gripper"}; }
  [[nodiscard]] std::string default_cost_function() const override { return "time-to-reach"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true, .gripper = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task, const demir::WorldView& w) const override {
    if (!w.spatial()) return std::nullopt;
    const auto p = w.object_pose(task.relinfo.string("object", ""));
    return p ? std::optional<demir::Vec2>(p->position) : std::nullopt;
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& task, const demir::WorldView& w) const override {
    return start_location(task, w);
  }
  [[nodiscard]] double estimated_duration(const demir::Task&, const demir::WorldView& w) const override {
    return w.spatial() ? s_.grip_time : 0.0;
  }
  // The gripper must be free, or already hold this task's item (a robot left holding it).
  [[nodiscard]] bool can_begin(const demir::Task& task, const demir::RobotState& robot) const override {
    return robot.held.empty() || robot.held == task.relinfo.string("object", "");
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext& ctx) const override {
    return std::make_unique<PickupExecution>(task, ctx, s_);
  }

 private:
  Settings s_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Pickup, "pickup", "1.0.0", "Table I pick-up: reach an item and grip it (needs a gripper)",
                         R"(task_types:
  pickup:
    stuck_time: 10       # s; asked to move but not moving this long: failed (default 10)
    approach_gap: 0.01   # m; gap left between the robot's rim and the item before gripping (default 0.01)
    grip_attempts: 20    # ticks of closing the gripper at one spot before looking elsewhere (default 20)
    search_radius: 1.0   # m; an item not within reach where believed is searched for by IR this far around (default 1.0; 0: no search)
    search_candidates: 30  # IR returns tried with the gripper before the search gives up (default 30)
    grip_time: 1.0       # s; estimated duration once at the item (default 1.0)
# a task of this type:
#   - id: pick_a
#     type: pickup
#     slots: [{capabilities: [gripper], count: 1}]
#     relinfo:
#       object: item_a   # id of a scenario object of kind 'item' (required)
)")
