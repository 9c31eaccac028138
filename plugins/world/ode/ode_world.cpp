// ODE world model: the arena in 3D with gravity and a floor plane. Boxes and items rest on the
// floor and their friction is the floor contact's (μ·N, ODE's friction pyramid, dContactApprox1),
// so pushing is physical. A robot is an upright cylinder whose wheels are modelled, as the
// drive's effect on the body, by a linear motor in the robot's frame (forward speed with the
// `max_force` traction limit, zero sideways speed with `max_lateral_force`) and an angular motor
// (yaw rate with `max_torque`; roll and pitch held at zero). Robot-floor contact is frictionless
// because the motors already are the wheels' grip.
#include <demir/control/placement.hpp>
#include <demir/control/robot_drive.hpp>
#include <demir/control/robot_model.hpp>
#include <demir/sdk/register.hpp>

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace {

using demir::control::RobotModel;

constexpr double kGravity = 9.81;         // m/s²
constexpr double kRobotHeight = 0.03;     // m, Khepera II body
constexpr double kBoxHeight = 0.1;        // m, boxes and obstacles: taller than a robot
constexpr double kItemHeight = 0.05;      // m
constexpr double kWallHeight = 0.1;       // m
constexpr int kMaxContacts = 8;

// What a geom is, for the contact rules.
struct GeomTag {
  enum Kind { floor, wall, robot, object } kind;
  int index;
};

// ODE's global data lives as long as this library, and its per-thread collision scratch data
// (a runner may step from a thread other than the one that created the world) as long as the
// thread: each is released by a destructor, so nothing ODE allocated outlives its owner (the
// sanitizer run's leak check holds the plugins to that).
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};
struct OdeThreadData {
  OdeThreadData() : ready(dAllocateODEDataForThread(dAllocateMaskAll) != 0) {}
  ~OdeThreadData() {
    if (ready) dCleanupODEAllDataForThread();
  }
  bool ready;
};

void init_ode_once() {
  static OdeLibrary library;
  thread_local OdeThreadData thread;
}

class OdeWorld final : public demir::WorldModel {
 public:
  static void validate_params(const demir::Params& params) { (void)OdeWorld(params); }
  explicit OdeWorld(const demir::Params& p) {
    std::vector<std::string> keys = RobotModel::keys();
    keys.insert(keys.end(), {"iterations", "contact_friction", "erp", "cfm", "placement_clearance", "max_step"});
    p.allow(keys);
    model_ = RobotModel::from_params(p);
    iterations_ = static_cast<int>(p.integer("iterations", 20));
    if (iterations_ < 1 || iterations_ > 1000) p.fail("iterations", "'iterations' must be in 1..1000");
    contact_friction_ = p.number("contact_friction", 0.3);
    erp_ = p.number("erp", 0.2);
    if (erp_ <= 0 || erp_ > 1) p.fail("erp", "'erp' must be in (0, 1]");
    cfm_ = p.number("cfm", 1e-5);
    clearance_ = p.number("placement_clearance", 0.02, "m");
    max_step_ = p.number("max_step", 0.02, "s");
    if (max_step_ <= 0) p.fail("max_step", "'max_step' must be > 0 s");
  }
  ~OdeWorld() override { destroy(); }
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  [[nodiscard]] Features features() const override { return {true, true, true, true, true, true}; }

  void setup(const demir::Scenario& scenario, const demir::Team& team, std::uint64_t seed) override {
    init_ode_once();  // here, not in the constructor: validate_params() constructs one and builds nothing
    destroy();
    time_ = 0.0;
    if (!(scenario.arena.x() > 0 && scenario.arena.y() > 0 && scenario.arena.allFinite()))
      throw demir::InputError("ode: the arena must have a positive, finite size");
    // Validate everything before building anything, so a refusal leaves no half-built world.
    std::unordered_map<std::string, int> seen;
    for (const auto& o : scenario.objects) {
      if (!seen.emplace(o.id, 0).second) throw demir::InputError(o.where, "object '" + o.id + "' is declared twice");
      if (!(o.size.x() > 0 && o.size.y() > 0 && o.size.allFinite())) throw demir::InputError(o.where, "object '" + o.id + "': size must be > 0 m");
      if (!(o.mass > 0 && std::isfinite(o.mass))) throw demir::InputError(o.where, "object '" + o.id + "': mass must be > 0 kg");
      if (!(o.friction >= 0 && std::isfinite(o.friction))) throw demir::InputError(o.where, "object '" + o.id + "': friction must be ≥ 0");
      if (o.pose) check_inside(o.pose->position, 0.0, scenario, o.where, "object '" + o.id + "'");
    }
    seen.clear();
    for (const auto& r : team.robots) {
      if (!seen.emplace(r.id, 0).second) throw demir::InputError(r.where, "robot '" + r.id + "' is declared twice");
      if (!(r.radius > 0 && std::isfinite(r.radius))) throw demir::InputError(r.where, "robot '" + r.id + "': radius must be > 0 m");
      if (!(r.max_speed >= 0 && std::isfinite(r.max_speed))) throw demir::InputError(r.where, "robot '" + r.id + "': max_speed must be ≥ 0 m/s");
      model_.check_speed(r);
      if (r.start) check_inside(r.start->position, r.radius, scenario, r.where, "robot '" + r.id + "'");
    }
    for (const auto& ob : scenario.obstacles)
      if (!(ob.size.x() > 0 && ob.size.y() > 0)) throw demir::InputError("ode: an obstacle needs a positive size");

    demir::control::Placer placer(scenario, seed, clearance_);
    for (const auto& o : scenario.objects)
      if (o.pose) placer.occupy(o.pose->position, demir::control::footprint_radius(o));
    for (const auto& r : team.robots)
      if (r.start) placer.occupy(r.start->position, r.radius);
    std::vector<demir::Pose2> object_poses, robot_poses;
    for (const auto& o : scenario.objects)
      object_poses.push_back(o.pose ? *o.pose : placer.place(demir::control::footprint_radius(o), "object '" + o.id + "'"));
    for (const auto& r : team.robots) robot_poses.push_back(r.start ? *r.start : placer.place(r.radius, "robot '" + r.id + "'"));

    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -kGravity);
    dWorldSetERP(world_, erp_);
    dWorldSetCFM(world_, cfm_);
    dWorldSetQuickStepNumIterations(world_, iterations_);
    dWorldSetAutoDisableFlag(world_, 0);
    space_ = dHashSpaceCreate(nullptr);
    dHashSpaceSetLevels(space_, -5, 1);  // cells from 3 cm to 2 m
    contacts_ = dJointGroupCreate(0);
    ray_ = dCreateRay(nullptr, model_.ir_range);
    probe_ = dCreateSphere(nullptr, 0.1);
    tags_.clear();
    tags_.reserve(8 + scenario.obstacles.size() + scenario.objects.size() + team.robots.size());
    rand_seed_ = static_cast<unsigned long>(seed);

    floor_ = dCreatePlane(space_, 0, 0, 1, 0);
    tag(floor_, GeomTag::floor, -1);
    const double X = scenario.arena.x(), Y = scenario.arena.y(), t = 0.1;
    if (scenario.walls) {
      add_static_box(X / 2, -t / 2, X + 2 * t, t, 0);
      add_static_box(X / 2, Y + t / 2, X + 2 * t, t, 0);
      add_static_box(-t / 2, Y / 2, t, Y + 2 * t, 0);
      add_static_box(X + t / 2, Y / 2, t, Y + 2 * t, 0);
    }
    for (const auto& ob : scenario.obstacles) add_static_box(ob.center.x(), ob.center.y(), ob.size.x(), ob.size.y(), ob.heading);
    for (std::size_t i = 0; i < scenario.objects.size(); ++i) add_object(scenario.objects[i], object_poses[i]);
    for (std::size_t i = 0; i < team.robots.size(); ++i) add_robot(team.robots[i], robot_poses[i]);
  }

  void step(double dt) override {
    if (!world_) throw demir::InputError("ode: step() before setup()");
    init_ode_once();
    if (!(dt > 0 && std::isfinite(dt))) throw demir::InputError("ode: step needs dt > 0 s, got " + std::to_string(dt));
    for (auto& r : robots_) {
      handle_grip(r);
      dJointSetLMotorParam(r.drive, dParamVel, r.v);
      dJointSetAMotorParam(r.turn, dParamVel3, r.w);
    }
    // Long steps are split: ODE's contacts go unstable well before Box2D's do.
    if (dt / max_step_ > 1e6) throw demir::InputError("ode: step dt = " + std::to_string(dt) + " s is over a million sub-steps");
    const int n = std::max(1, static_cast<int>(std::ceil(dt / max_step_ - 1e-9)));
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      dSpaceCollide(space_, this, &OdeWorld::near_callback);
      // ODE's solver reorders constraints with its global RNG; giving each world its own seed
      // keeps two worlds in one process (or one after another) reproducible.
      dRandSetSeed(rand_seed_);
      dWorldQuickStep(world_, h);
      rand_seed_ = dRandGetSeed();
      dJointGroupEmpty(contacts_);
    }
    time_ += dt;
  }

  [[nodiscard]] double time() const override { return time_; }

  [[nodiscard]] demir::RobotState robot(const std::string& id) const override {
    const Robot& r = robots_[index_of(id)];
    demir::RobotState s;
    s.pose = pose_of(r.body);
    const dReal* v = dBodyGetLinearVel(r.body);
    s.linear = v[0] * std::cos(s.pose.heading) + v[1] * std::sin(s.pose.heading);
    s.angular = dBodyGetAngularVel(r.body)[2];
    s.alive = r.alive;
    s.held = r.held >= 0 ? objects_[static_cast<std::size_t>(r.held)].def.id : "";
    s.proximity_angles.assign(RobotModel::kIrBearings.begin(), RobotModel::kIrBearings.end());
    s.proximity.reserve(RobotModel::kIrBearings.size());
    // Sensors are read on demand: a tick that does not look costs nothing. One space query with
    // a disc of IR reach finds what is near; most robots see nothing and skip the eight rays.
    const std::vector<dGeomID> near = nearby(r);
    for (double a : RobotModel::kIrBearings) s.proximity.push_back(near.empty() ? model_.ir_range : ray(near, r, s.pose, a));
    if (r.camera) {
      for (const auto& o : objects_) {
        if (!o.body || o.holder == static_cast<int>(&r - robots_.data())) continue;
        const demir::Pose2 op = pose_of(o.body);
        if (model_.sees(s.pose, op.position)) s.seen.push_back({o.def.id, o.def.kind, op});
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
    return pose_of(objects_[it->second].body);
  }

  void remove_object(const std::string& id) override {
    auto it = object_index_.find(id);
    if (it == object_index_.end()) throw demir::InputError("ode: no object '" + id + "' to remove");
    Object& o = objects_[it->second];
    if (!o.body) return;
    if (o.holder >= 0) release(robots_[static_cast<std::size_t>(o.holder)]);
    dGeomDestroy(o.geom);
    dBodyDestroy(o.body);
    o.geom = nullptr;
    o.body = nullptr;
  }

 private:
  struct Robot : demir::control::RobotDrive {
    demir::RobotSpec spec;
    dBodyID body{nullptr};
    dGeomID geom{nullptr};
    dJointID drive{nullptr}, turn{nullptr}, grip_joint{nullptr};
    bool gripper{false}, camera{false};
    int held{-1};
  };
  struct Object {
    demir::WorldObject def;
    dBodyID body{nullptr};
    dGeomID geom{nullptr};
    int holder{-1};
    double radius{0.0};
  };

  void destroy() {
    robots_.clear();
    objects_.clear();
    robot_index_.clear();
    object_index_.clear();
    if (ray_) dGeomDestroy(ray_);
    if (probe_) dGeomDestroy(probe_);
    if (contacts_) dJointGroupDestroy(contacts_);
    if (space_) dSpaceDestroy(space_);  // destroys the geoms it holds (cleanup mode on)
    if (world_) dWorldDestroy(world_);  // destroys bodies and joints
    ray_ = nullptr;
    probe_ = nullptr;
    contacts_ = nullptr;
    space_ = nullptr;
    world_ = nullptr;
  }

  static void check_inside(const demir::Vec2& c, double radius, const demir::Scenario& sc, const demir::SourceLocation& where,
                           const std::string& what) {
    if (!c.allFinite() || c.x() - radius < 0 || c.y() - radius < 0 || c.x() + radius > sc.arena.x() || c.y() + radius > sc.arena.y())
      throw demir::InputError(where, what + " is not inside the arena [0, " + std::to_string(sc.arena.x()) + "] × [0, " +
                                         std::to_string(sc.arena.y()) + "] m");
  }

  void tag(dGeomID g, GeomTag::Kind kind, int index) {
    tags_.push_back({kind, index});
    dGeomSetData(g, &tags_.back());  // tags_ never reallocates: reserved in setup()
  }

  void add_static_box(double cx, double cy, double sx, double sy, double heading) {
    dGeomID g = dCreateBox(space_, sx, sy, kWallHeight);
    dGeomSetPosition(g, cx, cy, kWallHeight / 2);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, heading);
    dGeomSetRotation(g, R);
    tag(g, GeomTag::wall, -1);
  }

  static void set_planar_pose(dBodyID b, const demir::Pose2& p, double z) {
    dBodySetPosition(b, p.position.x(), p.position.y(), z);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, p.heading);
    dBodySetRotation(b, R);
  }

  static demir::Pose2 pose_of(dBodyID b) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* R = dBodyGetRotation(b);  // row-major 3×4: heading from the body x axis
    return {{p[0], p[1]}, std::atan2(R[4], R[0])};
  }

  void add_object(const demir::WorldObject& def, const demir::Pose2& pose) {
    // Copy-constructed, never assigned: yaml-cpp's Node assignment allocates shared state from
    // this library's code, which would outlive it in the caller's Scenario after unloading.
    Object o{def};
    o.body = dBodyCreate(world_);
    dMass m;
    const bool round = demir::control::is_round(def);
    const double h = def.kind == "box" ? kBoxHeight : kItemHeight;
    if (round) {
      dMassSetCylinderTotal(&m, def.mass, 3, def.size.x() / 2, h);
      o.geom = dCreateCylinder(space_, def.size.x() / 2, h);
    } else {
      dMassSetBoxTotal(&m, def.mass, def.size.x(), def.size.y(), h);
      o.geom = dCreateBox(space_, def.size.x(), def.size.y(), h);
    }
    dBodySetMass(o.body, &m);
    dGeomSetBody(o.geom, o.body);
    set_planar_pose(o.body, pose, h / 2);
    o.radius = demir::control::footprint_radius(def);
    object_index_[def.id] = objects_.size();
    tag(o.geom, GeomTag::object, static_cast<int>(objects_.size()));
    objects_.push_back(std::move(o));
  }

  void add_robot(const demir::RobotSpec& spec, const demir::Pose2& pose) {
    Robot r;
    r.spec = spec;
    r.gripper = spec.has("gripper");
    r.camera = spec.has("camera");
    r.body = dBodyCreate(world_);
    dMass m;
    dMassSetCylinderTotal(&m, model_.mass, 3, spec.radius, kRobotHeight);
    dBodySetMass(r.body, &m);
    r.geom = dCreateCylinder(space_, spec.radius, kRobotHeight);
    dGeomSetBody(r.geom, r.body);
    set_planar_pose(r.body, pose, kRobotHeight / 2);

    r.drive = dJointCreateLMotor(world_, nullptr);
    dJointAttach(r.drive, r.body, nullptr);
    dJointSetLMotorNumAxes(r.drive, 2);
    // ODE takes a body-relative axis in world coordinates and keeps it in the body's frame.
    const double ch = std::cos(pose.heading), sh = std::sin(pose.heading);
    dJointSetLMotorAxis(r.drive, 0, 1, ch, sh, 0);   // forward
    dJointSetLMotorAxis(r.drive, 1, 1, -sh, ch, 0);  // sideways
    dJointSetLMotorParam(r.drive, dParamFMax, model_.max_force);
    dJointSetLMotorParam(r.drive, dParamFMax2, model_.max_lateral_force);
    dJointSetLMotorParam(r.drive, dParamVel2, 0.0);

    r.turn = dJointCreateAMotor(world_, nullptr);
    dJointAttach(r.turn, r.body, nullptr);
    dJointSetAMotorMode(r.turn, dAMotorUser);
    dJointSetAMotorNumAxes(r.turn, 3);
    dJointSetAMotorAxis(r.turn, 0, 0, 1, 0, 0);  // world x: no roll
    dJointSetAMotorAxis(r.turn, 1, 0, 0, 1, 0);  // world y: no pitch
    dJointSetAMotorAxis(r.turn, 2, 1, 0, 0, 1);  // robot z: yaw rate
    dJointSetAMotorParam(r.turn, dParamFMax, 10.0);
    dJointSetAMotorParam(r.turn, dParamFMax2, 10.0);
    dJointSetAMotorParam(r.turn, dParamFMax3, model_.max_torque);

    robot_index_[spec.id] = robots_.size();
    tag(r.geom, GeomTag::robot, static_cast<int>(robots_.size()));
    robots_.push_back(std::move(r));
  }

  [[nodiscard]] std::size_t index_of(const std::string& id) const {
    auto it = robot_index_.find(id);
    if (it == robot_index_.end()) throw demir::InputError("ode: no robot '" + id + "' in this world");
    return it->second;
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) { static_cast<OdeWorld*>(data)->collide(a, b); }

  void collide(dGeomID a, dGeomID b) {
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (!ba && !bb) return;
    if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;  // gripper and its item
    const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
    const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
    double mu = contact_friction_;
    if (ta->kind == GeomTag::floor || tb->kind == GeomTag::floor) {
      const GeomTag* other = ta->kind == GeomTag::floor ? tb : ta;
      if (other->kind == GeomTag::robot) {
        mu = 0.0;  // the wheels' grip is the drive motors'
      } else if (other->kind == GeomTag::object) {
        const Object& o = objects_[static_cast<std::size_t>(other->index)];
        if (o.holder >= 0) return;  // lifted by a gripper
        mu = o.def.friction;
      }
    }
    dContact c[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = mu;
      c[i].surface.soft_erp = 0.5;
      c[i].surface.soft_cfm = 1e-4;
      dJointID j = dJointCreateContact(world_, contacts_, &c[i]);
      dJointAttach(j, ba, bb);
    }
  }

  void handle_grip(Robot& r) {
    const auto g = r.grip;
    r.grip = demir::RobotCommand::Grip::none;  // one attempt per command
    if (g == demir::RobotCommand::Grip::release) {
      if (r.held >= 0) release(r);
      return;
    }
    if (g != demir::RobotCommand::Grip::grip || !r.gripper || r.held >= 0 || !r.alive) return;
    auto it = object_index_.find(r.grip_object);
    if (it == object_index_.end()) return;
    Object& o = objects_[it->second];
    if (!o.body || o.holder >= 0 || o.def.kind != "item") return;
    if (!model_.can_grip(pose_of(r.body), r.spec.radius, pose_of(o.body).position, o.radius)) return;
    r.grip_joint = dJointCreateFixed(world_, nullptr);
    dJointAttach(r.grip_joint, r.body, o.body);
    dJointSetFixed(r.grip_joint);
    o.holder = static_cast<int>(&r - robots_.data());
    r.held = static_cast<int>(it->second);
  }

  void release(Robot& r) {
    Object& o = objects_[static_cast<std::size_t>(r.held)];
    if (r.grip_joint) dJointDestroy(r.grip_joint);
    r.grip_joint = nullptr;
    o.holder = -1;
    r.held = -1;
  }

  // Geoms (other than the robot, what it carries and the floor) within IR reach of its rim.
  [[nodiscard]] std::vector<dGeomID> nearby(const Robot& r) const {
    const dReal* p = dBodyGetPosition(r.body);
    dGeomSphereSetRadius(probe_, r.spec.radius + model_.ir_range);
    dGeomSetPosition(probe_, p[0], p[1], p[2]);
    struct Found {
      dGeomID probe, self, carried, floor;
      std::vector<dGeomID> geoms;
    } found{probe_, r.geom, r.held >= 0 ? objects_[static_cast<std::size_t>(r.held)].geom : nullptr, floor_, {}};
    dSpaceCollide2(probe_, reinterpret_cast<dGeomID>(space_), &found, [](void* data, dGeomID o1, dGeomID o2) {
      auto* f = static_cast<Found*>(data);
      const dGeomID other = o1 == f->probe ? o2 : o1;
      if (other != f->self && other != f->carried && other != f->floor) f->geoms.push_back(other);
    });
    return found.geoms;
  }

  // One IR sensor: distance from the rim to the nearest of `near` along its bearing, capped at range.
  [[nodiscard]] double ray(const std::vector<dGeomID>& near, const Robot& r, const demir::Pose2& pose, double bearing) const {
    const double a = pose.heading + bearing;
    const double dx = std::cos(a), dy = std::sin(a);
    const double z = dBodyGetPosition(r.body)[2];
    dGeomRaySet(ray_, pose.position.x() + dx * r.spec.radius, pose.position.y() + dy * r.spec.radius, z, dx, dy, 0);
    dGeomRaySetLength(ray_, model_.ir_range);
    double best = model_.ir_range;
    for (dGeomID g : near) {
      dContactGeom c;
      if (dCollide(ray_, g, 1, &c, sizeof(c)) > 0) best = std::min(best, static_cast<double>(c.depth));
    }
    return best;
  }

  RobotModel model_;
  int iterations_{20};
  double contact_friction_{0.3}, erp_{0.2}, cfm_{1e-5}, clearance_{0.02}, max_step_{0.02};
  dWorldID world_{nullptr};
  dSpaceID space_{nullptr};
  dJointGroupID contacts_{nullptr};
  dGeomID floor_{nullptr};
  dGeomID ray_{nullptr};
  dGeomID probe_{nullptr};  // sphere of IR reach, outside the space
  unsigned long rand_seed_{0};
  double time_{0.0};
  std::vector<GeomTag> tags_;
  std::vector<Robot> robots_;
  std::vector<Object> objects_;
  std::unordered_map<std::string, std::size_t> robot_index_, object_index_;
};

}  // namespace

DEMIR_REGISTER_WORLD_MODEL(OdeWorld, "ode", "1.0.0",
                           "ODE 0.16 3D rigid bodies with gravity and a floor: Khepera II-like robots, IR, gripper, camera, pushing",
                           R"(world:
  id: ode
  params:
    wheel_radius: 0.0075       # m (default 0.0075)
    axle: 0.053                # m, distance between the wheels (default 0.053)
    max_wheel_speed: 10.0      # rad/s (default 10; with the wheel radius ≈ 0.075 m/s)
    robot_mass: 0.08           # kg (default 0.08, the Khepera II's 80 g)
    max_force: 0.5             # N, drive traction along the heading: bounds a push (default 0.5)
    max_lateral_force: 1.0     # N, sideways grip of the wheels (default 1.0)
    max_torque: 0.01           # N·m, yaw torque of the drive (default 0.01)
    ir_range: 0.1              # m, IR sensor range from the rim (default 0.1)
    gripper_reach: 0.03        # m, rim-to-rim gap within which an item can be gripped (default 0.03)
    gripper_cone: 1.0472       # rad, half-angle in front where gripping works (default π/3)
    camera_fov: 1.0472         # rad, camera's full field of view (default π/3)
    camera_range: 1.0          # m, camera range from the centre (default 1.0)
    iterations: 20             # ODE QuickStep solver iterations (default 20)
    contact_friction: 0.3      # body-to-body contact friction coefficient (default 0.3)
    erp: 0.2                   # ODE error reduction parameter, (0, 1] (default 0.2)
    cfm: 1.0e-5                # ODE constraint force mixing (default 1e-5)
    placement_clearance: 0.02  # m, least gap between randomly placed footprints (default 0.02)
    max_step: 0.02             # s, a longer step(dt) is split into equal sub-steps (default 0.02)
)")
