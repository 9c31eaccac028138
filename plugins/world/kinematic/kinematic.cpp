// kinematic: point robots that do exactly what they are told, within their speed limits. No
// collisions, no sensors; a gripper attaches an item within reach, and the item then rides on
// the robot. Fast and exact, for allocation experiments where physics does not matter.
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace {

using demir::Pose2;
using demir::Vec2;

// Uniform in [0, 1) from the raw 64-bit engine: unlike std::uniform_real_distribution, the same
// on every standard library, so a seed places robots identically everywhere.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Body {
  demir::RobotSpec spec;
  demir::RobotState state;
  demir::RobotCommand cmd;
};

struct Item {
  demir::WorldObject decl;
  Pose2 pose;
  std::string holder;  // robot id, "" when on the ground
  bool removed{false};
};

class Kinematic final : public demir::WorldModel {
 public:
  static void validate_params(const demir::Params& params) { (void)Kinematic(params); }
  explicit Kinematic(const demir::Params& params) {
    params.allow({"max_angular_speed", "reach", "clearance"});
    max_angular_ = params.number("max_angular_speed", 20.0, "rad/s");
    reach_ = params.number("reach", 0.05, "m");
    clearance_ = params.number("clearance", 0.01, "m");
    if (max_angular_ <= 0.0) params.fail("max_angular_speed", "must be > 0 rad/s");
  }

  [[nodiscard]] Features features() const override {
    Features f;
    f.spatial = true;
    f.collisions = false;
    f.proximity = false;
    f.gripper = true;
    f.camera = false;
    f.pushing = false;
    return f;
  }

  void setup(const demir::Scenario& scenario, const demir::Team& team, std::uint64_t seed) override {
    scenario_ = scenario;
    bodies_.clear();
    items_.clear();
    time_ = 0.0;
    std::mt19937_64 rng(seed);
    placed_.clear();
    for (const auto& o : scenario.objects)
      if (o.pose) placed_.push_back({o.pose->position, footprint(o)});
    for (const auto& r : team.robots)
      if (r.start) placed_.push_back({r.start->position, r.radius});
    for (const auto& o : scenario.objects) {
      Item it{o, o.pose.value_or(Pose2{}), "", false};
      if (!o.pose) it.pose = place(rng, footprint(o), "object '" + o.id + "'");
      items_.emplace(o.id, std::move(it));
    }
    for (const auto& r : team.robots) {
      Body b{r, {}, {}};
      b.state.pose = r.start ? *r.start : place(rng, r.radius, "robot '" + r.id + "'");
      if (!r.start) b.state.pose.heading = wrap(2.0 * M_PI * unit(rng));
      if (!bodies_.emplace(r.id, std::move(b)).second) throw demir::InputError("duplicate robot id '" + r.id + "'");
    }
  }

  void step(double dt) override {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("kinematic: step dt must be finite and > 0");
    for (auto& [id, b] : bodies_) {
      if (!b.state.alive) continue;
      const double v = std::clamp(b.cmd.linear, -b.spec.max_speed, b.spec.max_speed);
      const double w = std::clamp(b.cmd.angular, -max_angular_, max_angular_);
      integrate(b.state.pose, v, w, dt);
      clamp_to_arena(b.state.pose, b.spec.radius);
      b.state.linear = v;
      b.state.angular = w;
      apply_grip(id, b);
    }
    for (auto& [oid, it] : items_)
      if (!it.holder.empty()) it.pose = carried_pose(bodies_.at(it.holder), it);
    time_ += dt;
  }

  [[nodiscard]] double time() const override { return time_; }

  [[nodiscard]] demir::RobotState robot(const std::string& id) const override { return body(id).state; }

  void command(const std::string& id, const demir::RobotCommand& cmd) override {
    auto& b = body(id);
    if (!std::isfinite(cmd.linear) || !std::isfinite(cmd.angular))
      throw std::invalid_argument("kinematic: command for '" + id + "' is not finite");
    b.cmd = cmd;
  }

  void disable(const std::string& id) override {
    auto& b = body(id);
    b.state.alive = false;
    b.state.linear = b.state.angular = 0.0;
  }

  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    const auto it = items_.find(id);
    if (it == items_.end() || it->second.removed) return std::nullopt;
    return it->second.pose;
  }

  void remove_object(const std::string& id) override {
    const auto it = items_.find(id);
    if (it == items_.end()) return;
    it->second.removed = true;
    if (!it->second.holder.empty()) bodies_.at(it->second.holder).state.held.clear();
    it->second.holder.clear();
  }

 private:
  struct Disc {
    Vec2 c;
    double r;
  };

  static double wrap(double a) { return demir::wrap_angle(a); }
  static double footprint(const demir::WorldObject& o) { return 0.5 * o.size.norm(); }

  // The unicycle model, integrated exactly over dt for constant (v, w): an arc, or a segment.
  static void integrate(Pose2& p, double v, double w, double dt) {
    const double th = p.heading;
    if (std::abs(w) < 1e-12) {
      p.position += v * dt * Vec2(std::cos(th), std::sin(th));
    } else {
      const double th2 = th + w * dt;
      p.position += (v / w) * Vec2(std::sin(th2) - std::sin(th), std::cos(th) - std::cos(th2));
      p.heading = wrap(th2);
    }
  }

  // Without collisions the walls still bound the arena: a robot stops at them.
  void clamp_to_arena(Pose2& p, double r) const {
    if (!scenario_.walls) return;
    for (int k = 0; k < 2; ++k) {
      const double lo = std::min(r, scenario_.arena[k] / 2), hi = std::max(scenario_.arena[k] - r, lo);
      p.position[k] = std::clamp(p.position[k], lo, hi);
    }
  }

  void apply_grip(const std::string& id, Body& b) {
    using Grip = demir::RobotCommand::Grip;
    if (b.cmd.grip == Grip::release && !b.state.held.empty()) {
      items_.at(b.state.held).holder.clear();
      b.state.held.clear();
    } else if (b.cmd.grip == Grip::grip && b.state.held.empty() && b.spec.has("gripper")) {
      const auto it = items_.find(b.cmd.grip_object);
      if (it != items_.end() && !it->second.removed && it->second.holder.empty() && it->second.decl.kind == "item" &&
          demir::distance(it->second.pose.position, b.state.pose.position) <= b.spec.radius + reach_ + footprint(it->second.decl)) {
        it->second.holder = id;
        b.state.held = it->first;
      }
    }
    b.cmd.grip = Grip::none;  // a grip is an event, not a state: do it once
  }

  // A held item sits just in front of its robot.
  static Pose2 carried_pose(const Body& b, const Item& it) {
    const double ahead = b.spec.radius + footprint(it.decl);
    const auto& p = b.state.pose;
    return {p.position + ahead * Vec2(std::cos(p.heading), std::sin(p.heading)), p.heading};
  }

  // Rejection sampling inside the arena, clear of obstacles and of everything already placed.
  Pose2 place(std::mt19937_64& rng, double radius, const std::string& what) {
    const Vec2 lo = Vec2::Constant(radius + clearance_);
    const Vec2 span = scenario_.arena - 2.0 * lo;
    if (span.x() <= 0.0 || span.y() <= 0.0)
      throw demir::InputError("cannot place " + what + ": the arena is smaller than it");
    for (int attempt = 0; attempt < 20000; ++attempt) {
      const double x = lo.x() + span.x() * unit(rng);
      const double y = lo.y() + span.y() * unit(rng);
      const Vec2 c(x, y);
      const bool free = std::none_of(placed_.begin(), placed_.end(), [&](const Disc& d) {
                          return demir::distance(d.c, c) < d.r + radius + clearance_;
                        }) &&
                        std::none_of(scenario_.obstacles.begin(), scenario_.obstacles.end(), [&](const demir::Obstacle& o) {
                          return demir::distance(o.center, c) < 0.5 * o.size.norm() + radius + clearance_;
                        });
      if (free) {
        placed_.push_back({c, radius});
        return {c, 0.0};
      }
    }
    throw demir::InputError("cannot place " + what + " without overlap: the arena is too crowded; give start poses or a larger arena");
  }

  template <class Self>
  static auto& body_of(Self& self, const std::string& id) {
    const auto it = self.bodies_.find(id);
    if (it == self.bodies_.end()) throw std::invalid_argument("kinematic: no robot '" + id + "'");
    return it->second;
  }
  Body& body(const std::string& id) { return body_of(*this, id); }
  [[nodiscard]] const Body& body(const std::string& id) const { return body_of(*this, id); }

  double max_angular_{20.0};
  double reach_{0.05};
  double clearance_{0.01};
  demir::Scenario scenario_;
  std::map<std::string, Body> bodies_;
  std::map<std::string, Item> items_;
  std::vector<Disc> placed_;
  double time_{0.0};
};

}  // namespace

DEMIR_REGISTER_WORLD_MODEL(Kinematic, "kinematic", "1.0.0",
                           "Point robots moving exactly as commanded at up to max speed; gripper, no collisions",
                           R"(world:
  id: kinematic
  params:
    max_angular_speed: 20.0  # rad/s; turning-rate limit, large so turning is nearly instant (default 20)
    reach: 0.05              # m; gap between robot and item edges within which a grip succeeds (default 0.05)
    clearance: 0.01          # m; free gap kept between things placed at random (default 0.01)
)")
