// The abstract world: no space, commands ignored, the clock runs.
#include "params.hpp"

#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/plugin/plugin_failure.hpp>

#include <gtest/gtest.h>

namespace {

TEST(Abstract, NoSpaceAndCommandsIgnored) {
  demir::PluginLoader loader;
  auto w = loader.create<demir::WorldModel>("abstract", demir::test::yaml("{}"));
  const auto f = w->features();
  EXPECT_FALSE(f.spatial);
  EXPECT_FALSE(f.gripper || f.pushing || f.collisions || f.camera || f.proximity);
  demir::Team team;
  team.robots.resize(2);
  team.robots[0].id = "a";
  team.robots[0].start = demir::Pose2{{1, 2}, 0.5};
  team.robots[1].id = "b";
  demir::Scenario scenario;
  scenario.objects.push_back({"o", "item", demir::Pose2{{3, 3}, 0.0}, {0.04, 0.04}, 0.05, 0.5, {}, {}});
  w->setup(scenario, team, 1);
  w->command("a", demir::test::drive(0.075, 1.0));
  for (int i = 0; i < 10; ++i) w->step(0.5);
  EXPECT_DOUBLE_EQ(w->time(), 5.0);
  EXPECT_EQ(w->robot("a").pose.position, demir::Vec2(1, 2));
  EXPECT_EQ(w->robot("a").pose.heading, 0.5);
  EXPECT_EQ(w->robot("b").pose.position, demir::Vec2(0, 0));
  EXPECT_EQ(w->object_pose("o")->position, demir::Vec2(3, 3));
  w->remove_object("o");
  EXPECT_FALSE(w->object_pose("o"));
  w->disable("b");
  EXPECT_FALSE(w->robot("b").alive);
  // The plugin's std::invalid_argument reaches the caller as the kernel's PluginFailure.
  EXPECT_THROW(w->command("zz", {}), demir::PluginFailure);
  EXPECT_THROW(loader.create<demir::WorldModel>("abstract", demir::test::yaml("speed: 1")), demir::InputError);
}

}  // namespace
