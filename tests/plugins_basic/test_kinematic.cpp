// The kinematic world through the loader: exact motion, limits, gripper, seeded placement.
#include "params.hpp"

#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/plugin/plugin_failure.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using demir::test::yaml;

demir::RobotSpec robot(std::string id, std::optional<demir::Pose2> start = std::nullopt,
                       std::vector<std::string> caps = {}) {
  demir::RobotSpec r;
  r.id = std::move(id);
  r.start = start;
  r.capabilities = std::move(caps);
  return r;
}

std::shared_ptr<demir::WorldModel> make(demir::PluginLoader& loader, const std::string& params = "{}") {
  return loader.create<demir::WorldModel>("kinematic", yaml(params));
}

TEST(Kinematic, ReportsItsFeaturesHonestly) {
  demir::PluginLoader loader;
  const auto f = make(loader)->features();
  EXPECT_TRUE(f.spatial);
  EXPECT_TRUE(f.gripper);
  EXPECT_FALSE(f.collisions);
  EXPECT_FALSE(f.pushing);
  EXPECT_FALSE(f.proximity);
  EXPECT_FALSE(f.camera);
}

TEST(Kinematic, DrivesAtMaxSpeed) {
  demir::PluginLoader loader;
  auto w = make(loader);
  demir::Team team;
  team.robots = {robot("a", demir::Pose2{{1.0, 1.0}, 0.0})};
  w->setup({}, team, 1);
  w->command("a", demir::test::drive(0.5, 0.0));  // asks for more than the 0.075 m/s the robot can do
  for (int i = 0; i < 200; ++i) w->step(0.05);
  const auto s = w->robot("a");
  EXPECT_NEAR(s.pose.position.x(), 1.75, 1e-9);  // 0.075 m/s × 10 s = 0.75 m
  EXPECT_NEAR(s.pose.position.y(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.linear, 0.075);
  EXPECT_NEAR(w->time(), 10.0, 1e-9);
}

TEST(Kinematic, IntegratesArcsExactly) {
  demir::PluginLoader loader;
  auto w = make(loader);
  demir::Team team;
  team.robots = {robot("a", demir::Pose2{{2.5, 2.5}, 0.0})};
  w->setup({}, team, 1);
  // A full circle at v = 0.05 m/s, w = 0.5 rad/s: back to the start, whatever the step.
  w->command("a", demir::test::drive(0.05, 0.5));
  const double period = 2 * M_PI / 0.5;
  for (int i = 0; i < 10; ++i) w->step(period / 10);
  const auto s = w->robot("a");
  EXPECT_NEAR(s.pose.position.x(), 2.5, 1e-9);
  EXPECT_NEAR(s.pose.position.y(), 2.5, 1e-9);
  w->command("a", demir::test::drive(0.0, 0.5));
  w->step(M_PI / 0.5 / 2);  // a quarter turn on the spot
  EXPECT_NEAR(w->robot("a").pose.heading, M_PI / 2, 1e-9);
}

TEST(Kinematic, ClampsTurnRateToItsParam) {
  demir::PluginLoader loader;
  auto w = make(loader, "max_angular_speed: 1.0");
  demir::Team team;
  team.robots = {robot("a", demir::Pose2{{1, 1}, 0.0})};
  w->setup({}, team, 1);
  w->command("a", demir::test::drive(0.0, 100.0));
  w->step(0.5);
  EXPECT_NEAR(w->robot("a").pose.heading, 0.5, 1e-12);
  EXPECT_THROW(make(loader, "max_angular_speed: 0"), demir::InputError);
  EXPECT_THROW(make(loader, "max_angular_sped: 3"), demir::InputError);
}

TEST(Kinematic, StopsAtTheWalls) {
  demir::PluginLoader loader;
  auto w = make(loader);
  demir::Team team;
  team.robots = {robot("a", demir::Pose2{{4.9, 1.0}, 0.0})};
  w->setup({}, team, 1);
  w->command("a", demir::test::drive(1.0, 0.0));
  for (int i = 0; i < 100; ++i) w->step(0.1);
  EXPECT_NEAR(w->robot("a").pose.position.x(), 5.0 - team.robots[0].radius, 1e-12);
}

TEST(Kinematic, PlacementIsSeededAndFree) {
  demir::PluginLoader loader;
  demir::Team team;
  for (int i = 0; i < 20; ++i) team.robots.push_back(robot("r" + std::to_string(i)));
  demir::Scenario scenario;
  scenario.arena = {1.0, 1.0};
  auto a = make(loader), b = make(loader), c = make(loader);
  a->setup(scenario, team, 7);
  b->setup(scenario, team, 7);
  c->setup(scenario, team, 8);
  bool differs = false;
  for (std::size_t i = 0; i < team.robots.size(); ++i) {
    const auto pa = a->robot(team.robots[i].id).pose, pb = b->robot(team.robots[i].id).pose;
    EXPECT_EQ(pa.position, pb.position);
    EXPECT_EQ(pa.heading, pb.heading);
    differs |= pa.position != c->robot(team.robots[i].id).pose.position;
    for (int k = 0; k < 2; ++k) {
      EXPECT_GE(pa.position[k], team.robots[i].radius);
      EXPECT_LE(pa.position[k], 1.0 - team.robots[i].radius);
    }
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(demir::distance(pa.position, a->robot(team.robots[j].id).pose.position), 2 * 0.035);
  }
  EXPECT_TRUE(differs);
}

TEST(Kinematic, CrowdedArenaIsAClearError) {
  demir::PluginLoader loader;
  demir::Team team;
  for (int i = 0; i < 50; ++i) team.robots.push_back(robot("r" + std::to_string(i)));
  demir::Scenario scenario;
  scenario.arena = {0.3, 0.3};
  auto w = make(loader);
  try {
    w->setup(scenario, team, 1);
    FAIL() << "placed 50 robots in 0.3 m x 0.3 m";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too crowded"), std::string::npos) << e.what();
  }
}

TEST(Kinematic, GripperCarriesAnItemWithinReach) {
  demir::PluginLoader loader;
  auto w = make(loader);
  demir::Scenario scenario;
  scenario.objects.push_back({"near", "item", demir::Pose2{{1.1, 1.0}, 0.0}, {0.04, 0.04}, 0.05, 0.5, {}, {}});
  scenario.objects.push_back({"far", "item", demir::Pose2{{3.0, 3.0}, 0.0}, {0.04, 0.04}, 0.05, 0.5, {}, {}});
  demir::Team team;
  team.robots = {robot("g", demir::Pose2{{1.0, 1.0}, 0.0}, {"gripper"}), robot("n", demir::Pose2{{1.2, 1.0}, M_PI})};
  w->setup(scenario, team, 1);

  demir::RobotCommand far;
  far.grip = demir::RobotCommand::Grip::grip;
  far.grip_object = "far";
  w->command("g", far);
  w->step(0.05);
  EXPECT_EQ(w->robot("g").held, "");  // out of reach

  demir::RobotCommand grip = far;
  grip.grip_object = "near";
  w->command("n", grip);  // no gripper capability
  w->step(0.05);
  EXPECT_EQ(w->robot("n").held, "");

  w->command("g", grip);
  w->step(0.05);
  ASSERT_EQ(w->robot("g").held, "near");
  w->command("g", demir::test::drive(0.075, 0.0));
  for (int i = 0; i < 20; ++i) w->step(0.05);  // 7.5 cm forward
  const auto carried = w->object_pose("near");
  ASSERT_TRUE(carried);
  EXPECT_NEAR(carried->position.x(), 1.075 + 0.035 + 0.5 * std::hypot(0.04, 0.04), 1e-9);

  demir::RobotCommand release;
  release.grip = demir::RobotCommand::Grip::release;
  w->command("g", release);
  w->step(0.05);
  EXPECT_EQ(w->robot("g").held, "");
  const auto dropped = w->object_pose("near");
  w->command("g", demir::test::drive(0.075, 0.0));
  w->step(1.0);
  EXPECT_EQ(w->object_pose("near")->position, dropped->position);  // stays where it was let go

  w->remove_object("near");
  EXPECT_FALSE(w->object_pose("near"));
  EXPECT_FALSE(w->object_pose("nothing"));
}

TEST(Kinematic, DisabledRobotStopsAndBadCallsAreErrors) {
  demir::PluginLoader loader;
  auto w = make(loader);
  demir::Team team;
  team.robots = {robot("a", demir::Pose2{{1, 1}, 0.0})};
  w->setup({}, team, 1);
  w->command("a", demir::test::drive(0.075, 0.0));
  w->disable("a");
  w->step(1.0);
  EXPECT_FALSE(w->robot("a").alive);
  EXPECT_EQ(w->robot("a").pose.position, demir::Vec2(1, 1));
  // The plugin's std::invalid_argument reaches the caller as the kernel's PluginFailure.
  EXPECT_THROW((void)w->robot("b"), demir::PluginFailure);
  EXPECT_THROW(w->command("a", demir::test::drive(NAN, 0.0)), demir::PluginFailure);
  EXPECT_THROW(w->step(0.0), demir::PluginFailure);
}

}  // namespace
