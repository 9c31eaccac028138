// recharge: an out-of-tree task type that gives a robot back its consumable capacity. The robot
// drives to a charging station, stays docked for the charge time, and reports the capacity it
// regained through Progress::capacity_delta, once, with the achievement; the agent adds it to
// its curcs (clamped to the robot's `capacity`), and its selection sees the new value at once.
//
// relinfo:
//   station: [x, y]   # where the charger is, in the arena (required)
//   amount: 40        # capacity units restored (optional, > 0; default: fill up)
#include <demir/control/go_to_pose.hpp>
#include <demir/execution/saved_state.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

namespace {

struct Charge {
  demir::Vec2 station{demir::Vec2::Zero()};
  double amount{std::numeric_limits<double>::infinity()};  // +inf: fill up
};

// Reads the relinfo; `check` also refuses what a mission must not say (validate()).
Charge read(const demir::Task& task, const demir::Scenario& scenario, bool check) {
  const demir::Params& r = task.relinfo;
  if (check) r.allow({"station", "amount"});
  if (check && !r.has("station")) throw demir::InputError(r.empty() ? task.where : r.location(), "a recharge needs relinfo 'station'");
  Charge c;
  if (!r.has("station")) return c;
  c.station = r.child("station").as_vec2();
  if (check && (c.station.x() < 0 || c.station.y() < 0 || c.station.x() > scenario.arena.x() ||
                c.station.y() > scenario.arena.y()))
    r.fail("station", "the station is outside the arena");
  if (r.has("amount")) {
    c.amount = r.number("amount", 0.0, "capacity units");
    if (check && !(c.amount > 0 && c.amount < std::numeric_limits<double>::infinity()))
      r.fail("amount", "must be a finite number > 0");
  }
  return c;
}

class RechargeExecution final : public demir::TaskExecution {
 public:
  RechargeExecution(Charge charge, double tolerance, double charge_time)
      : charge_(charge), tolerance_(tolerance), charge_time_(charge_time) {}

  demir::Progress step(demir::ExecutionContext& ctx) override {
    demir::Progress p;
    if (done_) {  // the capacity was given once; later steps give nothing more
      p.status = demir::Progress::Status::achieved;
      p.fraction = 1.0;
      p.in_place = true;
      return p;
    }
    const bool docked = !ctx.spatial() || demir::distance(ctx.state().pose.position, charge_.station) <= tolerance_;
    if (!docked && charged_ == 0.0) {
      drive(ctx);
      p.detail = "going to the station";
      return p;
    }
    p.in_place = true;
    if (!ctx.coalition_in_place()) {
      ctx.command({});
      p.detail = "waiting at the station";
      return p;
    }
    ctx.command({});
    charged_ += ctx.dt();
    p.fraction = std::min(1.0, charged_ / charge_time_);
    if (charged_ < charge_time_ * (1.0 - 1e-9)) {
      p.detail = "charging";
      return p;
    }
    done_ = true;
    p.status = demir::Progress::Status::achieved;
    p.capacity_delta = charge_.amount;
    p.detail = "charged";
    return p;
  }

  [[nodiscard]] std::string save() const override {
    std::ostringstream out;
    out.precision(17);
    out << "charged=" << charged_ << ";done=" << (done_ ? 1 : 0);
    return out.str();
  }
  bool restore(const std::string& saved) override {
    demir::SavedState s(saved);
    const double charged = s.number("charged");
    const bool done = s.flag("done");
    if (!s.ok() || charged < 0) return false;
    charged_ = charged, done_ = done;
    return true;
  }

 private:
  void drive(demir::ExecutionContext& ctx) {
    demir::control::GoToPoseOptions o;
    o.max_speed = ctx.spec().max_speed;
    o.tolerance = tolerance_ / 2;  // aim inside the tolerance, so arrival is certain
    if (!go_) go_.emplace(charge_.station, std::nullopt, o);
    ctx.command(go_->step(ctx.state()));
  }

  Charge charge_;
  double tolerance_;
  double charge_time_;
  double charged_{0.0};  // s docked with the coalition in place
  bool done_{false};     // the capacity was given
  std::optional<demir::control::GoToPose> go_;
};

class Recharge final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Recharge(params); }
  explicit Recharge(const demir::Params& params) {
    params.allow({"tolerance", "charge_time"});
    tolerance_ = params.number("tolerance", 0.05, "m");
    charge_time_ = params.number("charge_time", 2.0, "s");
    if (!(tolerance_ > 0)) params.fail("tolerance", "must be > 0 m");
    if (!(charge_time_ > 0)) params.fail("charge_time", "must be > 0 s");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    (void)read(task, scenario, true);
  }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {.spatial = true}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task& task,
                                                          const demir::WorldView& world) const override {
    if (!world.spatial()) return std::nullopt;
    return read(task, world.scenario(), false).station;
  }
  [[nodiscard]] double estimated_duration(const demir::Task&, const demir::WorldView&) const override {
    return charge_time_;
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task,
                                                            demir::ExecutionContext& ctx) const override {
    return std::make_unique<RechargeExecution>(read(task, ctx.scenario(), false), tolerance_, charge_time_);
  }

 private:
  double tolerance_{0.05};
  double charge_time_{2.0};
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Recharge, "recharge", "1.0.0",
                         "Drive to a charging station and restore the robot's consumable capacity",
                         R"(task_types:
  recharge:
    tolerance: 0.05  # m; docked this close to the station (default 0.05)
    charge_time: 2   # s docked before the charge is done (default 2)
# a task of this type (reqcs 0: recharging uses no capacity):
#   - id: charge-1
#     type: recharge
#     relinfo:
#       station: [0.2, 1.8]  # [x, y] in the arena (required)
#       amount: 40           # capacity units restored (default: fill up)
)")
