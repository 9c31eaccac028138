// Box2D world model: the arena seen from above. Box2D has no ground, so ground friction is a
// b2FrictionJoint from every object to a static ground body (max force μ·m·g), and a robot's
// wheels are a friction joint to a kinematic body moving at the commanded velocity (max force
// `max_force`, the same in every direction: Box2D has no per-axis limit, so `max_lateral_force`
// is not used here; max torque `max_torque`). Pushing is therefore physical: a robot presses on a box with at most
// `max_force`, and the box moves only when the pushers together beat its friction.
#include <demir/control/placement.hpp>
#include <demir/control/robot_drive.hpp>
#include <demir/control/robot_model.hpp>
#include <demir/sdk/register.hpp>

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

namespace {

using demir::control::RobotModel;

constexpr double kGravity = 9.81;  // m/s², for the friction limits μ·m·g

class Box2dWorld final : public demir::WorldModel {
 public:
  static void validate_params(const demir::Params& params) { (void)Box2dWorld(params); }
  explicit Box2dWorld(const demir::Params& p) {
    std::vector<std::string> keys = RobotModel::keys();
    keys.insert(keys.end(), {"velocity_iterations", "position_iterations", "contact_friction", "placement_clearance"});
    p.allow(keys);
    model_ = RobotModel::from_params(p);
    velocity_iterations_ = static_cast<int>(p.integer("velocity_iterations", 8));
    position_iterations_ = static_cast<int>(p.integer("position_iterations", 3));
    if (velocity_iterations_ < 1 || velocity_iterations_ > 100) p.fail("velocity_iterations", "'velocity_iterations' must be in 1..100");
    if (position_iterations_ < 1 || position_iterations_ > 100) p.fail("position_iterations", "'position_iterations' must be in 1..100");
    contact_friction_ = p.number("contact_friction", 0.3);
    clearance_ = p.number("placement_clearance", 0.02, "m");
  }

  [[nodiscard]] Features features() const override { return {true, true, true, true, true, true}; }

  void setup(const demir::Scenario& scenario, const demir::Team& team, std::uint64_t seed) override {
    robots_.clear();
    objects_.clear();
    robot_index_.clear();
    object_index_.clear();
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    time_ = 0.0;
    if (!(scenario.arena.x() > 0 && scenario.arena.y() > 0 && std::isfinite(scenario.arena.x()) && std::isfinite(scenario.arena.y())))
      throw demir::InputError("box2d: the arena must have a positive, finite size");

    b2BodyDef gd;
    ground_ = world_->CreateBody(&gd);
    const float X = f(scenario.arena.x()), Y = f(scenario.arena.y()), t = 0.1f;
    if (scenario.walls) {
      add_static_box(X / 2, -t / 2, X / 2 + t, t / 2, 0);
      add_static_box(X / 2, Y + t / 2, X / 2 + t, t / 2, 0);
      add_static_box(-t / 2, Y / 2, t / 2, Y / 2 + t, 0);
      add_static_box(X + t / 2, Y / 2, t / 2, Y / 2 + t, 0);
    }
    for (const auto& ob : scenario.obstacles) {
      if (!(ob.size.x() > 0 && ob.size.y() > 0)) throw demir::InputError("box2d: an obstacle needs a positive size");
      add_static_box(f(ob.center.x()), f(ob.center.y()), f(ob.size.x() / 2), f(ob.size.y() / 2), f(ob.heading));
    }

    demir::control::Placer placer(scenario, seed, clearance_);
    for (const auto& o : scenario.objects) {
      check_object(o, scenario);
      if (o.pose) placer.occupy(o.pose->position, demir::control::footprint_radius(o));
    }
    for (const auto& r : team.robots) {
      if (!(r.radius > 0 && std::isfinite(r.radius))) throw demir::InputError(r.where, "robot '" + r.id + "': radius must be > 0 m");
      if (!(r.max_speed >= 0 && std::isfinite(r.max_speed))) throw demir::InputError(r.where, "robot '" + r.id + "': max_speed must be ≥ 0 m/s");
      model_.check_speed(r);
      if (robot_index_.count(r.id)) throw demir::InputError(r.where, "robot '" + r.id + "' is declared twice");
      robot_index_[r.id] = 0;
      if (r.start) {
        check_inside(r.start->position, r.radius, scenario, r.where, "robot '" + r.id + "'");
        placer.occupy(r.start->position, r.radius);
      }
    }
    robot_index_.clear();
    for (const auto& o : scenario.objects) {
      const demir::Pose2 pose = o.pose ? *o.pose : placer.place(demir::control::footprint_radius(o), "object '" + o.id + "'");
      add_object(o, pose);
    }
    for (const auto& r : team.robots) {
      const demir::Pose2 pose = r.start ? *r.start : placer.place(r.radius, "robot '" + r.id + "'");
      add_robot(r, pose);
    }
  }

  void step(double dt) override {
    if (!world_) throw demir::InputError("box2d: step() before setup()");
    if (!(dt > 0 && std::isfinite(dt))) throw demir::InputError("box2d: step needs dt > 0 s, got " + std::to_string(dt));
    for (auto& r : robots_) {
      handle_grip(r);
      drive(r);
    }
    world_->Step(f(dt), velocity_iterations_, position_iterations_);
    time_ += dt;
  }

  [[nodiscard]] double time() const override { return time_; }

  [[nodiscard]] demir::RobotState robot(const std::string& id) const override {
    const Robot& r = robots_[index_of(id)];
    demir::RobotState s;
    const b2Vec2 p = r.body->GetPosition();
    s.pose = {{p.x, p.y}, demir::wrap_angle(r.body->GetAngle())};
    const b2Vec2 fwd = r.body->GetWorldVector(b2Vec2(1.0f, 0.0f));
    s.linear = b2Dot(r.body->GetLinearVelocity(), fwd);
    s.angular = r.body->GetAngularVelocity();
    s.alive = r.alive;
    s.held = r.held >= 0 ? objects_[static_cast<std::size_t>(r.held)].def.id : "";
    s.proximity_angles.assign(RobotModel::kIrBearings.begin(), RobotModel::kIrBearings.end());
    s.proximity.reserve(RobotModel::kIrBearings.size());
    // Sensors are read on demand: a tick that does not look costs nothing. One broad-phase query
    // finds what lies within IR range; most robots see nothing and skip the eight rays.
    struct Nearby final : b2QueryCallback {
      const b2Body* self;
      const b2Body* carried;
      std::vector<b2Fixture*> found;
      bool ReportFixture(b2Fixture* fx) override {
        if (fx->GetBody() != self && fx->GetBody() != carried) found.push_back(fx);
        return true;
      }
    } near;
    near.self = r.body;
    near.carried = r.held >= 0 ? objects_[static_cast<std::size_t>(r.held)].body : nullptr;
    const float reach = f(r.spec.radius + model_.ir_range);
    b2AABB box;
    box.lowerBound = b2Vec2(p.x - reach, p.y - reach);
    box.upperBound = b2Vec2(p.x + reach, p.y + reach);
    world_->QueryAABB(&near, box);
    for (double a : RobotModel::kIrBearings) s.proximity.push_back(near.found.empty() ? model_.ir_range : ray(near.found, r, s.pose, a));
    if (r.camera) {
      for (const auto& o : objects_) {
        if (!o.body || o.holder == static_cast<int>(&r - robots_.data())) continue;
        const b2Vec2 op = o.body->GetPosition();
        if (model_.sees(s.pose, {op.x, op.y})) s.seen.push_back({o.def.id, o.def.kind, {{op.x, op.y}, demir::wrap_angle(o.body->GetAngle())}});
      }
    }
    return s;
  }

  void command(const std::string& id, const demir::RobotCommand& cmd) override {
    Robot& r = robots_[index_of(id)];
    r.apply(cmd, model_, r.spec.max_speed);
  }

  void disable(const std::string& id) override { robots_[index_of(id)].disable(); }

  [[nodiscard]] std::optional<demir::Pose2> object_pose(const std::string& id) const override {
    auto it = object_index_.find(id);
    if (it == object_index_.end() || !objects_[it->second].body) return std::nullopt;
    const b2Body* b = objects_[it->second].body;
    return demir::Pose2{{b->GetPosition().x, b->GetPosition().y}, demir::wrap_angle(b->GetAngle())};
  }

  void remove_object(const std::string& id) override {
    auto it = object_index_.find(id);
    if (it == object_index_.end()) throw demir::InputError("box2d: no object '" + id + "' to remove");
    Object& o = objects_[it->second];
    if (!o.body) return;
    if (o.holder >= 0) release(robots_[static_cast<std::size_t>(o.holder)], false);
    world_->DestroyBody(o.body);  // destroys its joints too
    o.body = nullptr;
    o.friction = nullptr;
  }

 private:
  struct Robot : demir::control::RobotDrive {
    demir::RobotSpec spec;
    b2Body* body{nullptr};
    b2Body* driver{nullptr};  // kinematic, moving at the command; the wheels pull toward it
    bool gripper{false}, camera{false};
    int held{-1};
    b2Joint* weld{nullptr};
  };
  struct Object {
    demir::WorldObject def;
    b2Body* body{nullptr};
    b2Joint* friction{nullptr};
    int holder{-1};
    double radius{0.0};
  };

  static float f(double x) { return static_cast<float>(x); }

  void add_static_box(float cx, float cy, float hx, float hy, float angle) {
    b2PolygonShape s;
    s.SetAsBox(hx, hy, b2Vec2(cx, cy), angle);
    b2FixtureDef fd;
    fd.shape = &s;
    fd.friction = f(contact_friction_);
    ground_->CreateFixture(&fd);
  }

  static void check_inside(const demir::Vec2& c, double radius, const demir::Scenario& sc, const demir::SourceLocation& where,
                           const std::string& what) {
    if (!c.allFinite() || c.x() - radius < 0 || c.y() - radius < 0 || c.x() + radius > sc.arena.x() || c.y() + radius > sc.arena.y())
      throw demir::InputError(where, what + " is not inside the arena [0, " + std::to_string(sc.arena.x()) + "] × [0, " +
                                         std::to_string(sc.arena.y()) + "] m");
  }

  void check_object(const demir::WorldObject& o, const demir::Scenario& sc) {
    if (object_index_.count(o.id)) throw demir::InputError(o.where, "object '" + o.id + "' is declared twice");
    object_index_[o.id] = 0;
    if (!(o.size.x() > 0 && o.size.y() > 0 && o.size.allFinite())) throw demir::InputError(o.where, "object '" + o.id + "': size must be > 0 m");
    if (!(o.mass > 0 && std::isfinite(o.mass))) throw demir::InputError(o.where, "object '" + o.id + "': mass must be > 0 kg");
    if (!(o.friction >= 0 && std::isfinite(o.friction))) throw demir::InputError(o.where, "object '" + o.id + "': friction must be ≥ 0");
    if (o.pose) check_inside(o.pose->position, demir::control::footprint_radius(o) * 0.0, sc, o.where, "object '" + o.id + "'");
  }

  // Ground friction of a body resting on the floor with uniform pressure.
  b2Joint* ground_friction(b2Body* body, double mass, double mu, double reach) {
    b2FrictionJointDef jd;
    jd.Initialize(ground_, body, body->GetWorldCenter());
    jd.maxForce = f(mu * mass * kGravity);
    jd.maxTorque = f(mu * mass * kGravity * reach);
    return world_->CreateJoint(&jd);
  }

  void add_object(const demir::WorldObject& def, const demir::Pose2& pose) {
    // Copy-constructed, never assigned: yaml-cpp's Node assignment allocates shared state from
    // this library's code, which would outlive it in the caller's Scenario after unloading.
    Object o{def};
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(f(pose.position.x()), f(pose.position.y()));
    bd.angle = f(pose.heading);
    o.body = world_->CreateBody(&bd);
    b2FixtureDef fd;
    fd.friction = f(contact_friction_);
    b2CircleShape circle;
    b2PolygonShape poly;
    double reach;  // mean distance of the footprint from its centre, for the friction torque
    if (demir::control::is_round(def)) {
      circle.m_radius = f(def.size.x() / 2);
      fd.shape = &circle;
      fd.density = f(def.mass / (M_PI * def.size.x() * def.size.x() / 4));
      reach = def.size.x() / 3;
    } else {
      poly.SetAsBox(f(def.size.x() / 2), f(def.size.y() / 2));
      fd.shape = &poly;
      fd.density = f(def.mass / (def.size.x() * def.size.y()));
      reach = (def.size.x() + def.size.y()) / 5.2;
    }
    o.body->CreateFixture(&fd);
    o.radius = demir::control::footprint_radius(def);
    o.friction = ground_friction(o.body, def.mass, def.friction, reach);
    object_index_[def.id] = objects_.size();
    objects_.push_back(std::move(o));
  }

  void add_robot(const demir::RobotSpec& spec, const demir::Pose2& pose) {
    Robot r;
    r.spec = spec;
    r.gripper = spec.has("gripper");
    r.camera = spec.has("camera");
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(f(pose.position.x()), f(pose.position.y()));
    bd.angle = f(pose.heading);
    r.body = world_->CreateBody(&bd);
    b2CircleShape c;
    c.m_radius = f(spec.radius);
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = f(model_.mass / (M_PI * spec.radius * spec.radius));
    fd.friction = f(contact_friction_);
    r.body->CreateFixture(&fd);
    b2BodyDef kd;
    kd.type = b2_kinematicBody;
    kd.position = bd.position;
    kd.angle = bd.angle;
    r.driver = world_->CreateBody(&kd);
    b2FrictionJointDef jd;
    jd.Initialize(r.driver, r.body, r.body->GetWorldCenter());
    jd.maxForce = f(model_.max_force);
    jd.maxTorque = f(model_.max_torque);
    world_->CreateJoint(&jd);
    robot_index_[spec.id] = robots_.size();
    robots_.push_back(std::move(r));
  }

  [[nodiscard]] std::size_t index_of(const std::string& id) const {
    auto it = robot_index_.find(id);
    if (it == robot_index_.end()) throw demir::InputError("box2d: no robot '" + id + "' in this world");
    return it->second;
  }

  // The wheels: a friction joint to a kinematic "driver" body that moves at the commanded
  // velocity, so the solver drives the robot toward it with at most max_force and max_torque,
  // solved together with the contacts; a blocked robot therefore pushes with exactly max_force.
  void drive(Robot& r) {
    const float a = r.body->GetAngle();
    r.driver->SetTransform(r.body->GetPosition(), a);
    r.driver->SetLinearVelocity(f(r.v) * b2Vec2(std::cos(a), std::sin(a)));
    r.driver->SetAngularVelocity(f(r.w));
  }

  void handle_grip(Robot& r) {
    const auto g = r.grip;
    r.grip = demir::RobotCommand::Grip::none;  // one attempt per command
    if (g == demir::RobotCommand::Grip::release) {
      if (r.held >= 0) release(r, true);
      return;
    }
    if (g != demir::RobotCommand::Grip::grip || !r.gripper || r.held >= 0 || !r.alive) return;
    auto it = object_index_.find(r.grip_object);
    if (it == object_index_.end()) return;
    Object& o = objects_[it->second];
    if (!o.body || o.holder >= 0 || o.def.kind != "item") return;
    const b2Vec2 rp = r.body->GetPosition(), op = o.body->GetPosition();
    if (!model_.can_grip({{rp.x, rp.y}, r.body->GetAngle()}, r.spec.radius, {op.x, op.y}, o.radius)) return;
    b2WeldJointDef wd;
    wd.Initialize(r.body, o.body, op);
    wd.collideConnected = false;
    r.weld = world_->CreateJoint(&wd);
    // Lifted by the gripper: it no longer drags on the floor.
    if (o.friction) world_->DestroyJoint(o.friction);
    o.friction = nullptr;
    o.holder = static_cast<int>(&r - robots_.data());
    r.held = static_cast<int>(it->second);
  }

  void release(Robot& r, bool keep_object) {
    Object& o = objects_[static_cast<std::size_t>(r.held)];
    if (r.weld) world_->DestroyJoint(r.weld);
    r.weld = nullptr;
    o.holder = -1;
    r.held = -1;
    if (keep_object && o.body) {
      o.body->SetLinearVelocity(r.body->GetLinearVelocity());
      o.friction = ground_friction(o.body, o.def.mass, o.def.friction,
                                   demir::control::is_round(o.def) ? o.def.size.x() / 3 : (o.def.size.x() + o.def.size.y()) / 5.2);
    }
  }

  // One IR sensor: distance from the rim to the nearest of `near` along its bearing, capped at range.
  [[nodiscard]] double ray(const std::vector<b2Fixture*>& near, const Robot& r, const demir::Pose2& pose, double bearing) const {
    const double a = pose.heading + bearing;
    const demir::Vec2 d{std::cos(a), std::sin(a)};
    const demir::Vec2 p1 = pose.position + d * r.spec.radius, p2 = pose.position + d * (r.spec.radius + model_.ir_range);
    b2RayCastInput in;
    in.p1 = b2Vec2(f(p1.x()), f(p1.y()));
    in.p2 = b2Vec2(f(p2.x()), f(p2.y()));
    in.maxFraction = 1.0f;
    float best = 1.0f;
    for (b2Fixture* fx : near) {
      // A ray cast from inside a shape misses it, and Box2D lets touching bodies overlap by its
      // slop (about 5 mm): the sensor is pressed into what it touches, which reads 0, not range.
      if (fx->TestPoint(in.p1)) return 0.0;
      b2RayCastOutput out;
      if (fx->RayCast(&out, in, 0)) best = std::min(best, out.fraction);
    }
    return static_cast<double>(best) * model_.ir_range;
  }

  RobotModel model_;
  int velocity_iterations_{8}, position_iterations_{3};
  double contact_friction_{0.3}, clearance_{0.02};
  std::unique_ptr<b2World> world_;
  b2Body* ground_{nullptr};
  double time_{0.0};
  std::vector<Robot> robots_;
  std::vector<Object> objects_;
  std::unordered_map<std::string, std::size_t> robot_index_, object_index_;
};

}  // namespace

DEMIR_REGISTER_WORLD_MODEL(Box2dWorld, "box2d", "1.0.0",
                           "Box2D 2.4 top-down rigid bodies: Khepera II-like robots, IR, gripper, camera, pushing with ground friction",
                           R"(world:
  id: box2d
  params:
    wheel_radius: 0.0075       # m (default 0.0075)
    axle: 0.053                # m, distance between the wheels (default 0.053)
    max_wheel_speed: 10.0      # rad/s (default 10; with the wheel radius ≈ 0.075 m/s)
    robot_mass: 0.08           # kg (default 0.08, the Khepera II's 80 g)
    max_force: 0.5             # N, drive traction along the heading: bounds a push (default 0.5)
    max_lateral_force: 1.0     # N, sideways grip (default 1.0; unused by box2d: its grip is max_force in every direction)
    max_torque: 0.01           # N·m, yaw torque of the drive (default 0.01)
    ir_range: 0.1              # m, IR sensor range from the rim (default 0.1)
    gripper_reach: 0.03        # m, rim-to-rim gap within which an item can be gripped (default 0.03)
    gripper_cone: 1.0472       # rad, half-angle in front where gripping works (default π/3)
    camera_fov: 1.0472         # rad, camera's full field of view (default π/3)
    camera_range: 1.0          # m, camera range from the centre (default 1.0)
    velocity_iterations: 8     # Box2D solver velocity iterations (default 8)
    position_iterations: 3     # Box2D solver position iterations (default 3)
    contact_friction: 0.3      # body-to-body contact friction coefficient (default 0.3)
    placement_clearance: 0.02  # m, least gap between randomly placed footprints (default 0.02)
)")
