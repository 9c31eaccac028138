// Real-time factor (simulated s per wall s, counter "rtf") of the box2d and ode plugins through
// demir's WorldModel, and of a raw loop of the same engine stepping the same bodies (the same
// shapes, masses, joints, contact rules and per-step velocity targets) without demir. The ratio
// raw/demir per engine and size is the plugin's overhead. dt = 10 ms; N robots and N objects.
//
//   bench_world --benchmark_counters_tabular=true
#include <demir/control/placement.hpp>
#include <demir/control/robot_model.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>

#include <benchmark/benchmark.h>
#include <box2d/box2d.h>
#include <ode/ode.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

constexpr double kDt = 0.01;
constexpr int kStepsPerIteration = 10;  // 0.1 s simulated per iteration

struct Layout {
  demir::Scenario scenario;
  demir::Team team;
  std::vector<demir::Pose2> robot_poses, object_poses;
};

// N robots and N objects (alternating items and boxes), placed by the plugins' own Placer so the
// raw loops start from the very same poses.
Layout layout(int n) {
  Layout l;
  for (int i = 0; i < n; ++i) {
    demir::WorldObject o;
    o.id = "o" + std::to_string(i);
    o.kind = i % 2 ? "box" : "item";
    o.size = i % 2 ? demir::Vec2{0.08, 0.08} : demir::Vec2{0.04, 0.04};
    o.mass = i % 2 ? 0.2 : 0.05;
    l.scenario.objects.push_back(o);
    demir::RobotSpec r;
    r.id = "r" + std::to_string(i);
    l.team.robots.push_back(r);
  }
  demir::control::Placer p(l.scenario, 11, 0.02);
  for (auto& o : l.scenario.objects) {
    o.pose = p.place(demir::control::footprint_radius(o), o.id);
    l.object_poses.push_back(*o.pose);
  }
  for (auto& r : l.team.robots) {
    r.start = p.place(r.radius, r.id);
    l.robot_poses.push_back(*r.start);
  }
  return l;
}

// The same wander for every engine: forward at full speed, turning by a per-robot rate that
// changes every simulated second.
double turn_rate(std::size_t robot, long step) { return 1.5 * std::sin(0.7 * static_cast<double>(robot) + 0.01 * static_cast<double>(step / 100)); }

void report(benchmark::State& state, long steps) {
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(steps) * kDt, benchmark::Counter::kIsRate);
}

// ---- through demir -------------------------------------------------------------------------

void demir_world(benchmark::State& state, const char* id, bool sense) {
  const int n = static_cast<int>(state.range(0));
  demir::PluginLoader loader;
  Layout l = layout(n);
  auto w = loader.create<demir::WorldModel>(id, demir::Params{});
  w->setup(l.scenario, l.team, 11);
  const demir::control::RobotModel model;
  long step = 0;
  for (auto _ : state) {
    for (int k = 0; k < kStepsPerIteration; ++k, ++step) {
      for (std::size_t i = 0; i < l.team.robots.size(); ++i) {
        demir::RobotCommand c;
        c.linear = 0.075;
        c.angular = turn_rate(i, step);
        w->command(l.team.robots[i].id, c);
      }
      w->step(kDt);
      if (sense)
        for (const auto& r : l.team.robots) benchmark::DoNotOptimize(w->robot(r.id));
    }
  }
  report(state, step);
}

// ---- raw Box2D: the plugin's bodies and joints, no demir -----------------------------------

void raw_box2d(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Layout l = layout(n);
  const demir::control::RobotModel m;
  b2World world(b2Vec2(0, 0));
  b2BodyDef gd;
  b2Body* ground = world.CreateBody(&gd);
  auto wall = [&](float cx, float cy, float hx, float hy) {
    b2PolygonShape s;
    s.SetAsBox(hx, hy, b2Vec2(cx, cy), 0);
    b2FixtureDef fd;
    fd.shape = &s;
    fd.friction = 0.3f;
    ground->CreateFixture(&fd);
  };
  wall(2.5f, -0.05f, 2.6f, 0.05f);
  wall(2.5f, 5.05f, 2.6f, 0.05f);
  wall(-0.05f, 2.5f, 0.05f, 2.6f);
  wall(5.05f, 2.5f, 0.05f, 2.6f);
  for (std::size_t i = 0; i < l.scenario.objects.size(); ++i) {
    const auto& o = l.scenario.objects[i];
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(l.object_poses[i].position.x()), static_cast<float>(l.object_poses[i].position.y()));
    b2Body* b = world.CreateBody(&bd);
    b2CircleShape c;
    b2PolygonShape p;
    b2FixtureDef fd;
    fd.friction = 0.3f;
    if (o.kind == "item") {
      c.m_radius = static_cast<float>(o.size.x() / 2);
      fd.shape = &c;
      fd.density = static_cast<float>(o.mass / (M_PI * o.size.x() * o.size.x() / 4));
    } else {
      p.SetAsBox(static_cast<float>(o.size.x() / 2), static_cast<float>(o.size.y() / 2));
      fd.shape = &p;
      fd.density = static_cast<float>(o.mass / (o.size.x() * o.size.y()));
    }
    b->CreateFixture(&fd);
    b2FrictionJointDef jd;
    jd.Initialize(ground, b, b->GetWorldCenter());
    jd.maxForce = static_cast<float>(o.friction * o.mass * 9.81);
    jd.maxTorque = static_cast<float>(o.friction * o.mass * 9.81 * (o.kind == "item" ? o.size.x() / 3 : (o.size.x() + o.size.y()) / 5.2));
    world.CreateJoint(&jd);
  }
  std::vector<b2Body*> robots, drivers;
  for (const auto& pose : l.robot_poses) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(pose.position.x()), static_cast<float>(pose.position.y()));
    bd.angle = static_cast<float>(pose.heading);
    b2Body* b = world.CreateBody(&bd);
    b2CircleShape c;
    c.m_radius = 0.035f;
    b2FixtureDef fd;
    fd.shape = &c;
    fd.density = static_cast<float>(m.mass / (M_PI * 0.035 * 0.035));
    fd.friction = 0.3f;
    b->CreateFixture(&fd);
    bd.type = b2_kinematicBody;
    b2Body* k = world.CreateBody(&bd);
    b2FrictionJointDef jd;
    jd.Initialize(k, b, b->GetWorldCenter());
    jd.maxForce = static_cast<float>(m.max_force);
    jd.maxTorque = static_cast<float>(m.max_torque);
    world.CreateJoint(&jd);
    robots.push_back(b);
    drivers.push_back(k);
  }
  long step = 0;
  for (auto _ : state) {
    for (int s = 0; s < kStepsPerIteration; ++s, ++step) {
      for (std::size_t i = 0; i < robots.size(); ++i) {
        demir::RobotCommand c;
        c.linear = 0.075;
        c.angular = turn_rate(i, step);
        auto [v, w] = m.achievable(c, 0.075);
        const float a = robots[i]->GetAngle();
        drivers[i]->SetTransform(robots[i]->GetPosition(), a);
        drivers[i]->SetLinearVelocity(static_cast<float>(v) * b2Vec2(std::cos(a), std::sin(a)));
        drivers[i]->SetAngularVelocity(static_cast<float>(w));
      }
      world.Step(static_cast<float>(kDt), 8, 3);
    }
  }
  report(state, step);
}

// ---- raw ODE: the plugin's bodies, motors and contact rules, no demir ----------------------

struct RawOde {
  dWorldID world;
  dSpaceID space;
  dJointGroupID contacts;
  std::vector<int> tags;  // per geom: 0 floor, 1 wall, 2 robot, 3 + object index
  std::vector<double> friction;
  static void near(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<RawOde*>(data);
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (!ba && !bb) return;
    const int ta = *static_cast<int*>(dGeomGetData(a)), tb = *static_cast<int*>(dGeomGetData(b));
    double mu = 0.3;
    if (ta == 0 || tb == 0) {
      const int other = ta == 0 ? tb : ta;
      mu = other == 2 ? 0.0 : self->friction[static_cast<std::size_t>(other - 3)];
    }
    dContact c[8];
    const int k = dCollide(a, b, 8, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < k; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = mu;
      c[i].surface.soft_erp = 0.5;
      c[i].surface.soft_cfm = 1e-4;
      dJointAttach(dJointCreateContact(self->world, self->contacts, &c[i]), ba, bb);
    }
  }
};

void raw_ode(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Layout l = layout(n);
  const demir::control::RobotModel m;
  dInitODE2(0);
  RawOde r;
  r.world = dWorldCreate();
  dWorldSetGravity(r.world, 0, 0, -9.81);
  dWorldSetERP(r.world, 0.2);
  dWorldSetCFM(r.world, 1e-5);
  dWorldSetQuickStepNumIterations(r.world, 20);
  dWorldSetAutoDisableFlag(r.world, 0);
  r.space = dHashSpaceCreate(nullptr);
  dHashSpaceSetLevels(r.space, -5, 1);
  r.contacts = dJointGroupCreate(0);
  r.tags.reserve(static_cast<std::size_t>(2 * n + 8));
  auto tag = [&](dGeomID g, int t) {
    r.tags.push_back(t);
    dGeomSetData(g, &r.tags.back());
  };
  tag(dCreatePlane(r.space, 0, 0, 1, 0), 0);
  auto wall = [&](double cx, double cy, double sx, double sy) {
    dGeomID g = dCreateBox(r.space, sx, sy, 0.1);
    dGeomSetPosition(g, cx, cy, 0.05);
    tag(g, 1);
  };
  wall(2.5, -0.05, 5.2, 0.1);
  wall(2.5, 5.05, 5.2, 0.1);
  wall(-0.05, 2.5, 0.1, 5.2);
  wall(5.05, 2.5, 0.1, 5.2);
  for (std::size_t i = 0; i < l.scenario.objects.size(); ++i) {
    const auto& o = l.scenario.objects[i];
    r.friction.push_back(o.friction);
    dBodyID b = dBodyCreate(r.world);
    dMass ms;
    dGeomID g;
    const double h = o.kind == "box" ? 0.1 : 0.05;
    if (o.kind == "item") {
      dMassSetCylinderTotal(&ms, o.mass, 3, o.size.x() / 2, h);
      g = dCreateCylinder(r.space, o.size.x() / 2, h);
    } else {
      dMassSetBoxTotal(&ms, o.mass, o.size.x(), o.size.y(), h);
      g = dCreateBox(r.space, o.size.x(), o.size.y(), h);
    }
    dBodySetMass(b, &ms);
    dGeomSetBody(g, b);
    dBodySetPosition(b, l.object_poses[i].position.x(), l.object_poses[i].position.y(), h / 2);
    tag(g, 3 + static_cast<int>(i));
  }
  std::vector<dBodyID> bodies;
  std::vector<dJointID> drives, turns;
  for (const auto& pose : l.robot_poses) {
    dBodyID b = dBodyCreate(r.world);
    dMass ms;
    dMassSetCylinderTotal(&ms, m.mass, 3, 0.035, 0.03);
    dBodySetMass(b, &ms);
    dGeomID g = dCreateCylinder(r.space, 0.035, 0.03);
    dGeomSetBody(g, b);
    dBodySetPosition(b, pose.position.x(), pose.position.y(), 0.015);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 0, 1, pose.heading);
    dBodySetRotation(b, R);
    tag(g, 2);
    dJointID d = dJointCreateLMotor(r.world, nullptr);
    dJointAttach(d, b, nullptr);
    dJointSetLMotorNumAxes(d, 2);
    dJointSetLMotorAxis(d, 0, 1, std::cos(pose.heading), std::sin(pose.heading), 0);
    dJointSetLMotorAxis(d, 1, 1, -std::sin(pose.heading), std::cos(pose.heading), 0);
    dJointSetLMotorParam(d, dParamFMax, m.max_force);
    dJointSetLMotorParam(d, dParamFMax2, m.max_lateral_force);
    dJointID t = dJointCreateAMotor(r.world, nullptr);
    dJointAttach(t, b, nullptr);
    dJointSetAMotorMode(t, dAMotorUser);
    dJointSetAMotorNumAxes(t, 3);
    dJointSetAMotorAxis(t, 0, 0, 1, 0, 0);
    dJointSetAMotorAxis(t, 1, 0, 0, 1, 0);
    dJointSetAMotorAxis(t, 2, 1, 0, 0, 1);
    dJointSetAMotorParam(t, dParamFMax, 10.0);
    dJointSetAMotorParam(t, dParamFMax2, 10.0);
    dJointSetAMotorParam(t, dParamFMax3, m.max_torque);
    bodies.push_back(b);
    drives.push_back(d);
    turns.push_back(t);
  }
  long step = 0;
  for (auto _ : state) {
    for (int s = 0; s < kStepsPerIteration; ++s, ++step) {
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        demir::RobotCommand c;
        c.linear = 0.075;
        c.angular = turn_rate(i, step);
        auto [v, w] = m.achievable(c, 0.075);
        dJointSetLMotorParam(drives[i], dParamVel, v);
        dJointSetAMotorParam(turns[i], dParamVel3, w);
      }
      dSpaceCollide(r.space, &r, &RawOde::near);
      dWorldQuickStep(r.world, kDt);
      dJointGroupEmpty(r.contacts);
    }
  }
  report(state, step);
  dJointGroupDestroy(r.contacts);
  dSpaceDestroy(r.space);
  dWorldDestroy(r.world);
}

void box2d_demir(benchmark::State& s) { demir_world(s, "box2d", false); }
void box2d_demir_sensing(benchmark::State& s) { demir_world(s, "box2d", true); }
void ode_demir(benchmark::State& s) { demir_world(s, "ode", false); }
void ode_demir_sensing(benchmark::State& s) { demir_world(s, "ode", true); }

}  // namespace

BENCHMARK(raw_box2d)->Arg(20)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(box2d_demir)->Arg(20)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(box2d_demir_sensing)->Arg(20)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(raw_ode)->Arg(20)->Arg(30)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(ode_demir)->Arg(20)->Arg(30)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(ode_demir_sensing)->Arg(20)->Arg(30)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(0.5);

BENCHMARK_MAIN();
