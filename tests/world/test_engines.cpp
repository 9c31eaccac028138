// The controllers driving real engines (Box2D, ODE) through the plugin loader, and the plugins'
// own parameter handling. The contract suite covers the WorldModel interface itself.
#include <demir/control/cover_region.hpp>
#include <demir/control/go_to_pose.hpp>
#include <demir/control/push_object.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>
#include <fstream>
#include <thread>
#include <iterator>
#include <yaml-cpp/yaml.h>

namespace {

using demir::Pose2;
using demir::Vec2;
namespace control = demir::control;

constexpr double kDt = 0.01;

class Engine : public ::testing::TestWithParam<std::string> {
 protected:
  std::shared_ptr<demir::WorldModel> make(const std::string& yaml = "{}") {
    return loader_.create<demir::WorldModel>(GetParam(), demir::Params(YAML::Load(yaml), "world.yaml"));
  }
  static demir::RobotSpec robot(const std::string& id, Pose2 start, std::vector<std::string> caps = {}) {
    demir::RobotSpec r;
    r.id = id;
    r.start = start;
    r.capabilities = std::move(caps);
    return r;
  }
  demir::PluginLoader loader_;
};

TEST_P(Engine, GoToPoseSteersAroundAnObstacle) {
  demir::Scenario sc;
  sc.obstacles.push_back({{1.5, 1.0}, {0.1, 0.3}, 0.0});
  auto w = make();
  w->setup(sc, demir::Team{{robot("r", {{1.0, 1.0}, 0.0})}}, 1);
  control::GoToPose go({2.0, 1.02});
  double t = 0, closest = 1e9;
  while (!go.done() && t < 60) {
    w->command("r", go.step(w->robot("r")));
    w->step(kDt);
    t += kDt;
    const Vec2 p = w->robot("r").pose.position;
    // Gap between the robot's rim and the obstacle's rectangle.
    const Vec2 out{std::max(0.0, std::abs(p.x() - 1.5) - 0.05), std::max(0.0, std::abs(p.y() - 1.0) - 0.15)};
    closest = std::min(closest, out.norm() - 0.035);
  }
  EXPECT_TRUE(go.done()) << "stuck at " << w->robot("r").pose.position.transpose();
  EXPECT_GT(closest, -0.002) << "pressed into the obstacle";
}

TEST_P(Engine, TwoRobotsPushTheHeavyBoxToAGoal) {
  // The coalition behaviour end to end: each robot runs its own PushObject on its own lane.
  demir::Scenario sc;
  demir::WorldObject box;
  box.id = "heavy";
  box.kind = "box";
  box.size = {0.2, 0.2};
  box.mass = 0.5;
  box.friction = 0.15;
  box.pose = Pose2{{2.0, 2.0}, 0.0};
  sc.objects = {box};
  auto w = make();
  w->setup(sc, demir::Team{{robot("a", {{1.6, 1.7}, 0.5}), robot("b", {{1.6, 2.2}, -0.3})}}, 1);
  const Vec2 goal{2.6, 2.3};
  control::PushOptions o;
  o.object_half = 0.1;
  o.tolerance = 0.08;
  // Lanes follow the robots' order across the push line (a is on the right): crossing lanes
  // would make the two meet behind the box.
  o.lane = -0.045;
  control::PushObject pa(goal, o);
  o.lane = 0.045;
  control::PushObject pb(goal, o);
  double t = 0;
  while (!(pa.done() && pb.done()) && t < 120) {
    const Pose2 obj = *w->object_pose("heavy");
    pa.observe(obj);
    pb.observe(obj);
    w->command("a", pa.step(w->robot("a")));
    w->command("b", pb.step(w->robot("b")));
    w->step(kDt);
    t += kDt;
  }
  EXPECT_LT(demir::distance(w->object_pose("heavy")->position, goal), 0.1)
      << "box at " << w->object_pose("heavy")->position.transpose() << " after " << t << " s";
}

TEST_P(Engine, OneRobotAlonePushingTheHeavyBoxGetsNowhere) {
  demir::Scenario sc;
  demir::WorldObject box;
  box.id = "heavy";
  box.kind = "box";
  box.size = {0.2, 0.2};
  box.mass = 0.5;
  box.friction = 0.15;
  box.pose = Pose2{{2.0, 2.0}, 0.0};
  sc.objects = {box};
  auto w = make();
  w->setup(sc, demir::Team{{robot("a", {{1.6, 2.0}, 0.0})}}, 1);
  control::PushOptions o;
  o.object_half = 0.1;
  control::PushObject p({2.6, 2.0}, o);
  for (int k = 0; k < 3000; ++k) {
    p.observe(*w->object_pose("heavy"));
    w->command("a", p.step(w->robot("a")));
    w->step(kDt);
  }
  EXPECT_LT(demir::distance(w->object_pose("heavy")->position, box.pose->position), 0.05);
  EXPECT_EQ(p.phase(), control::PushObject::Phase::push) << "it should be pushing, and failing";
}

TEST_P(Engine, CameraSeesObjectsInItsFieldOfViewOnly) {
  demir::Scenario sc;
  demir::WorldObject a, b;
  a.id = "ahead";
  a.kind = "item";
  a.pose = Pose2{{1.5, 1.0}, 0.0};
  b.id = "behind";
  b.kind = "item";
  b.pose = Pose2{{0.5, 1.0}, 0.0};
  sc.objects = {a, b};
  auto w = make();
  w->setup(sc, demir::Team{{robot("cam", {{1.0, 1.0}, 0.0}, {"camera"}), robot("blind", {{1.0, 2.0}, 0.0})}}, 1);
  w->step(kDt);
  const auto s = w->robot("cam");
  ASSERT_EQ(s.seen.size(), 1u);
  EXPECT_EQ(s.seen[0].object, "ahead");
  EXPECT_NEAR(s.seen[0].pose.position.x(), 1.5, 1e-3);
  EXPECT_TRUE(w->robot("blind").seen.empty()) << "a robot without a camera saw something";
}

TEST_P(Engine, ParamsAreCheckedWithTheirLocation) {
  try {
    (void)make("max_forse: 1.0\n");
    FAIL() << "a misspelt key was accepted";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_force"), std::string::npos) << "no suggestion in: " << e.what();
  }
  try {
    (void)make("axle: -0.1\n");
    FAIL() << "a negative axle was accepted";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().file, "world.yaml");
    EXPECT_EQ(e.where().line, 1);
  }
}

TEST_P(Engine, MaxForceParamDecidesWhetherOneRobotSuffices) {
  // With twice the traction one robot moves the heavy box: the limit, not geometry, is what stops it.
  demir::Scenario sc;
  demir::WorldObject box;
  box.id = "heavy";
  box.kind = "box";
  box.size = {0.2, 0.2};
  box.mass = 0.5;
  box.friction = 0.15;
  box.pose = Pose2{{2.0, 2.0}, 0.0};
  sc.objects = {box};
  auto w = make("max_force: 1.0\n");
  w->setup(sc, demir::Team{{robot("a", {{2.0 - 0.1 - 0.038, 2.0}, 0.0})}}, 1);
  demir::RobotCommand c;
  c.linear = 0.075;
  for (int k = 0; k < 2000; ++k) {
    w->command("a", c);
    w->step(kDt);
  }
  EXPECT_GT(demir::distance(w->object_pose("heavy")->position, box.pose->position), 0.5);
}

TEST_P(Engine, BadScenarioIsAnInputErrorWithTheObjectsLocation) {
  demir::Scenario sc;
  demir::WorldObject o;
  o.id = "outside";
  o.kind = "box";
  o.pose = Pose2{{7.0, 1.0}, 0.0};
  o.where = {"mission.yaml", 12, 5};
  sc.objects = {o};
  auto w = make();
  try {
    w->setup(sc, demir::Team{}, 1);
    FAIL() << "an object outside the arena was accepted";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().line, 12);
  }
  sc.objects[0].pose = Pose2{{1.0, 1.0}, 0.0};
  sc.objects[0].mass = 0.0;
  EXPECT_THROW(w->setup(sc, demir::Team{}, 1), demir::InputError);
  sc.objects[0].mass = 1.0;
  sc.objects.push_back(sc.objects[0]);
  EXPECT_THROW(w->setup(sc, demir::Team{}, 1), demir::InputError) << "duplicate id";
}

TEST_P(Engine, ReadmeShowsTheManifestYamlAndItsValuesAreAccepted) {
  const auto& rec = loader_.find(demir::plugin::Kind::world_model, GetParam());
  std::ifstream in(std::string(DEMIR_SOURCE_DIR) + "/plugins/world/" + GetParam() + "/README.md");
  ASSERT_TRUE(in) << "no README.md for " << GetParam();
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(readme.find(rec.example_yaml), std::string::npos) << "README's YAML block differs from the manifest's";
  const YAML::Node doc = YAML::Load(rec.example_yaml);
  ASSERT_EQ(doc["world"]["id"].as<std::string>(), GetParam());
  auto w = loader_.create<demir::WorldModel>(GetParam(), demir::Params(doc["world"]["params"], "example"));
  w->setup(demir::Scenario{}, demir::Team{{robot("r", {{1, 1}, 0})}}, 1);
  w->step(kDt);
}

TEST_P(Engine, TwoWorldsSteppedInterleavedReplayAWorldSteppedAlone) {
  // ODE's solver RNG is process-global; each world must keep its own stream.
  demir::Team team;
  for (int i = 0; i < 20; ++i) {
    demir::RobotSpec r;
    r.id = "r" + std::to_string(i);
    team.robots.push_back(r);
  }
  auto run = [&](demir::WorldModel& w, int k) {
    for (std::size_t i = 0; i < team.robots.size(); ++i) {
      demir::RobotCommand c;
      c.linear = 0.075;
      c.angular = std::sin(0.1 * k + static_cast<double>(i));
      w.command(team.robots[i].id, c);
    }
    w.step(kDt);
  };
  auto alone = make(), a = make(), b = make();
  alone->setup(demir::Scenario{}, team, 5);
  a->setup(demir::Scenario{}, team, 5);
  b->setup(demir::Scenario{}, team, 9);
  for (int k = 0; k < 300; ++k) {
    run(*alone, k);
    run(*a, k);
    run(*b, k);
    run(*b, k);
  }
  for (const auto& r : team.robots) {
    EXPECT_EQ(alone->robot(r.id).pose.position, a->robot(r.id).pose.position) << r.id;
    EXPECT_EQ(alone->robot(r.id).pose.heading, a->robot(r.id).pose.heading) << r.id;
  }
}

TEST_P(Engine, CoverRegionSweepsTheRegion) {
  auto w = make();
  w->setup(demir::Scenario{}, demir::Team{{robot("r", {{0.5, 0.5}, 0.0})}}, 1);
  control::CoverRegion cover({1.2, 1.0}, {0.5, 0.3}, 0.1);
  std::vector<Vec2> cells;
  for (double x = 1.0; x <= 1.4 + 1e-9; x += 0.1)
    for (double y = 0.9; y <= 1.1 + 1e-9; y += 0.1) cells.emplace_back(x, y);
  std::vector<double> near(cells.size(), 1e9);
  double t = 0;
  while (!cover.done() && t < 120) {
    w->command("r", cover.step(w->robot("r")));
    w->step(kDt);
    t += kDt;
    const Vec2 p = w->robot("r").pose.position;
    for (std::size_t i = 0; i < cells.size(); ++i) near[i] = std::min(near[i], demir::distance(p, cells[i]));
  }
  ASSERT_TRUE(cover.done()) << "not done after " << t << " s";
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_LT(near[i], 0.08) << "cell " << cells[i].transpose() << " missed";
}

TEST_P(Engine, GripperRobotFetchesAnItemIntoAZone) {
  // Go to the item, grip it, follow a path to the zone, release: the carry task end to end.
  demir::Scenario sc;
  demir::WorldObject cup;
  cup.id = "cup";
  cup.kind = "item";
  cup.pose = Pose2{{1.5, 1.0}, 0.0};
  sc.objects = {cup};
  sc.zones.push_back({"drop", {1.0, 2.0}, {0.3, 0.3}, {}});
  auto w = make();
  w->setup(sc, demir::Team{{robot("g", {{1.0, 1.0}, 0.0}, {"gripper"})}}, 1);
  control::GoToPoseOptions o;
  o.tolerance = 0.01;
  // Stop with the rim 1.5 cm short of the item, facing it.
  control::GoToPose approach({1.5 - 0.02 - 0.035 - 0.015, 1.0}, 0.0, o);
  double t = 0;
  while (!approach.done() && t < 60) {
    w->command("g", approach.step(w->robot("g")));
    w->step(kDt);
    t += kDt;
  }
  ASSERT_TRUE(approach.done());
  demir::RobotCommand grip;
  grip.grip = demir::RobotCommand::Grip::grip;
  grip.grip_object = "cup";
  w->command("g", grip);
  w->step(kDt);
  ASSERT_EQ(w->robot("g").held, "cup");
  control::FollowPath path({{1.3, 1.5}, {1.0, 2.0}});
  while (!path.done() && t < 120) {
    w->command("g", path.step(w->robot("g")));
    w->step(kDt);
    t += kDt;
  }
  ASSERT_TRUE(path.done());
  demir::RobotCommand release;
  release.grip = demir::RobotCommand::Grip::release;
  w->command("g", release);
  w->step(kDt);
  EXPECT_EQ(w->robot("g").held, "");
  EXPECT_TRUE(sc.zones[0].contains(w->object_pose("cup")->position)) << "cup at " << w->object_pose("cup")->position.transpose();
}

TEST_P(Engine, SteppingFromAnotherThreadGivesTheSameRun) {
  demir::Team team;
  for (int i = 0; i < 10; ++i) {
    demir::RobotSpec r;
    r.id = "r" + std::to_string(i);
    team.robots.push_back(r);
  }
  auto run = [&](demir::WorldModel& w) {
    for (int k = 0; k < 200; ++k) {
      for (const auto& r : team.robots) {
        demir::RobotCommand c;
        c.linear = 0.075;
        c.angular = 0.8;
        w.command(r.id, c);
      }
      w.step(kDt);
    }
  };
  auto here = make(), there = make();
  here->setup(demir::Scenario{}, team, 2);
  there->setup(demir::Scenario{}, team, 2);
  run(*here);
  std::thread worker([&] { run(*there); });
  worker.join();
  for (const auto& r : team.robots) EXPECT_EQ(here->robot(r.id).pose.position, there->robot(r.id).pose.position) << r.id;
}

INSTANTIATE_TEST_SUITE_P(Physics, Engine, ::testing::Values("box2d", "ode"),
                         [](const auto& info) { return info.param; });

}  // namespace
