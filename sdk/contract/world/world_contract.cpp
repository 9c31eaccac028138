// The world contract: what every world model plugin must do, checked through the plugin loader
// exactly as a run uses it. A test needing a feature the plugin does not claim (features())
// is skipped with the reason; a claimed feature must work.
//
//   demir_world_contract --plugin box2d [--plugin-dir DIR] [gtest options]
#include <demir/interfaces/world_model.hpp>
#include <demir/sdk/contract/params_contract.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {

using demir::Pose2;
using demir::RobotCommand;
using demir::Vec2;

constexpr double kDt = 0.01;          // s, the step every test uses
constexpr double kRadius = 0.035;     // m, Khepera II
// The "heavy" box of docs/physics.md: its ground friction μ·m·g = 0.736 N lies between one
// robot's push (max_force 0.5 N) and two robots' (1.0 N).
constexpr double kHeavyMass = 0.5;      // kg
constexpr double kHeavyFriction = 0.15;
constexpr double kHeavySide = 0.2;      // m

demir::RobotSpec robot(const std::string& id, std::optional<Pose2> start, std::vector<std::string> caps = {}) {
  demir::RobotSpec r;
  r.id = id;
  r.start = start;
  r.capabilities = std::move(caps);
  return r;
}

// A 4 cm item, as the gripper takes them.
demir::WorldObject small_item(const std::string& id, Pose2 pose) {
  demir::WorldObject item;
  item.id = id;
  item.kind = "item";
  item.size = {0.04, 0.04};
  item.pose = pose;
  return item;
}

// A macro, not a helper: GTEST_SKIP() only leaves the function it is written in.
#define DEMIR_NEED_SPATIAL() \
  if (!features_.spatial) GTEST_SKIP() << "plugin is not spatial (features().spatial == false)"

RobotCommand drive(double linear = 0.0, double angular = 0.0) {
  RobotCommand c;
  c.linear = linear;
  c.angular = angular;
  return c;
}

class WorldContract : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& put = demir::contract::PluginUnderTest::get();
    loader_ = put.loader();
    try {
      world_ = make();
    } catch (const std::exception& e) {
      FAIL() << "cannot create world plugin '" << put.id << "': " << e.what();
    }
    features_ = world_->features();
  }
  std::shared_ptr<demir::WorldModel> make() {
    return loader_->create<demir::WorldModel>(demir::contract::PluginUnderTest::get().id, demir::Params{});
  }
  static demir::Scenario arena() { return demir::Scenario{}; }  // 5 m × 5 m with walls
  void run(demir::WorldModel& w, double seconds) {
    const int n = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < n; ++i) w.step(kDt);
  }

  std::unique_ptr<demir::PluginLoader> loader_;
  std::shared_ptr<demir::WorldModel> world_;
  demir::WorldModel::Features features_;
};

TEST_F(WorldContract, DrivesStraightAtTheCommandedSpeed) {
  DEMIR_NEED_SPATIAL();
  demir::Team team{{robot("r", Pose2{{1.0, 2.5}, 0.3})}};
  world_->setup(arena(), team, 1);
  world_->command("r", drive(0.05, 0.0));
  const Vec2 start = world_->robot("r").pose.position;
  run(*world_, 10.0);
  const auto s = world_->robot("r");
  const double travelled = demir::distance(s.pose.position, start);
  EXPECT_NEAR(travelled, 0.5, 0.025) << "10 s at 0.05 m/s";
  EXPECT_NEAR(demir::wrap_angle(s.pose.heading - 0.3), 0.0, 0.02) << "heading drifted while driving straight";
  EXPECT_NEAR(s.linear, 0.05, 0.0025);
  EXPECT_NEAR(world_->time(), 10.0, 1e-9);
}

TEST_F(WorldContract, LinearSpeedIsCappedAtTheRobotsMaxSpeed) {
  DEMIR_NEED_SPATIAL();
  demir::Team team{{robot("r", Pose2{{1.0, 2.5}, 0.0})}};
  team.robots[0].max_speed = 0.04;
  world_->setup(arena(), team, 1);
  world_->command("r", drive(1.0, 0.0));
  run(*world_, 5.0);
  EXPECT_NEAR(world_->robot("r").pose.position.x() - 1.0, 0.2, 0.01);
}

TEST_F(WorldContract, RotatesInPlace) {
  DEMIR_NEED_SPATIAL();
  demir::Team team{{robot("r", Pose2{{2.5, 2.5}, 0.0})}};
  world_->setup(arena(), team, 1);
  world_->command("r", drive(0.0, 1.0));
  double turned = 0.0, last = 0.0;
  for (int i = 0; i < 300; ++i) {
    world_->step(kDt);
    const double h = world_->robot("r").pose.heading;
    turned += demir::wrap_angle(h - last);
    last = h;
  }
  EXPECT_NEAR(turned, 3.0, 0.15) << "3 s at 1 rad/s";
  EXPECT_LT(demir::distance(world_->robot("r").pose.position, {2.5, 2.5}), 0.005) << "the centre moved while rotating in place";
}

TEST_F(WorldContract, TwoRobotsNeverOverlap) {
  DEMIR_NEED_SPATIAL();
  if (!features_.collisions) GTEST_SKIP() << "plugin has no collisions";
  demir::Team team{{robot("a", Pose2{{2.2, 2.5}, 0.0}), robot("b", Pose2{{2.8, 2.5}, M_PI})}};
  world_->setup(arena(), team, 1);
  double closest = 1e9;
  for (int i = 0; i < 800; ++i) {
    world_->command("a", drive(0.075, 0.0));
    world_->command("b", drive(0.075, 0.0));
    world_->step(kDt);
    closest = std::min(closest, demir::distance(world_->robot("a").pose.position, world_->robot("b").pose.position));
  }
  EXPECT_GE(closest, 2 * kRadius - 0.006) << "robots interpenetrated";
  EXPECT_LT(closest, 2 * kRadius + 0.01) << "they should have met head-on";
}

TEST_F(WorldContract, WallsHold) {
  DEMIR_NEED_SPATIAL();
  if (!features_.collisions) GTEST_SKIP() << "plugin has no collisions";
  demir::Team team{{robot("w", Pose2{{0.3, 2.5}, M_PI}), robot("c", Pose2{{4.6, 4.6}, M_PI / 4})}};
  world_->setup(arena(), team, 1);
  world_->command("w", drive(0.075, 0.0));
  world_->command("c", drive(0.075, 0.0));  // into the corner
  double min_x = 1e9, max_c = -1e9;
  for (int i = 0; i < 1000; ++i) {
    world_->step(kDt);
    min_x = std::min(min_x, world_->robot("w").pose.position.x());
    const auto c = world_->robot("c").pose.position;
    max_c = std::max({max_c, c.x(), c.y()});
  }
  EXPECT_GE(min_x, kRadius - 0.006) << "robot went through the x = 0 wall";
  EXPECT_LE(max_c, 5.0 - kRadius + 0.006) << "robot went through the corner";
  EXPECT_LT(min_x, kRadius + 0.01) << "robot should have reached the wall";
}

TEST_F(WorldContract, ProximitySensorsSeeAWall) {
  DEMIR_NEED_SPATIAL();
  if (!features_.proximity) GTEST_SKIP() << "plugin has no IR proximity sensors";
  demir::Team team{{robot("r", Pose2{{kRadius + 0.05, 2.5}, M_PI})}};
  world_->setup(arena(), team, 1);
  world_->step(kDt);
  const auto s = world_->robot("r");
  ASSERT_EQ(s.proximity.size(), s.proximity_angles.size());
  ASSERT_EQ(s.proximity.size(), 8u) << "Khepera II has 8 IR sensors";
  double nearest = 1e9, farthest = 0;
  for (std::size_t i = 0; i < s.proximity.size(); ++i) {
    if (std::abs(demir::wrap_angle(s.proximity_angles[i])) < 0.3) nearest = std::min(nearest, s.proximity[i]);
    farthest = std::max(farthest, s.proximity[i]);
  }
  EXPECT_NEAR(nearest, 0.05 / std::cos(0.1745), 0.01) << "front sensors should see the wall 5 cm ahead";
  EXPECT_NEAR(farthest, 0.1, 1e-6) << "sensors that see nothing read their range";
}

TEST_F(WorldContract, ProximitySensorsPressedAgainstARobotReadNearlyZero) {
  // A robot driving into one that stands still: in contact, its front sensors touch the other's
  // rim and read (almost) nothing between. Engines let touching bodies overlap by a few mm, and a
  // ray cast from inside a shape may miss it: a robot blind to what it is pressed against
  // pushes on for ever instead of steering round (campaign box2d runs, issue 14).
  DEMIR_NEED_SPATIAL();
  if (!features_.proximity || !features_.collisions) GTEST_SKIP() << "plugin has no IR proximity sensors or no collisions";
  demir::Team team{{robot("a", Pose2{{2.0, 2.5}, 0.0}), robot("b", Pose2{{2.2, 2.5}, 0.0})}};
  world_->setup(arena(), team, 1);
  // Steps of 0.1 s, the campaign's time step: Box2D's overlap in contact is then its full slop.
  for (int i = 0; i < 50; ++i) {
    world_->command("a", drive(0.075, 0.0));
    world_->step(0.1);
  }
  const auto s = world_->robot("a");
  ASSERT_LT(demir::distance(s.pose.position, world_->robot("b").pose.position), 2 * kRadius + 0.002) << "a should be pressed against b";
  for (std::size_t i = 0; i < s.proximity.size(); ++i) {
    if (std::abs(demir::wrap_angle(s.proximity_angles[i])) < 0.3) {
      EXPECT_LT(s.proximity[i], 0.01) << "front sensor at " << s.proximity_angles[i] << " rad, pressed against b";
    }
  }
}

TEST_F(WorldContract, GripperAttachesCarriesAndReleases) {
  DEMIR_NEED_SPATIAL();
  if (!features_.gripper) GTEST_SKIP() << "plugin has no gripper";
  demir::Scenario sc = arena();
  const demir::WorldObject item = small_item("cup", Pose2{{1.0 + kRadius + 0.02 + 0.01, 1.0}, 0.0});
  sc.objects = {item, small_item("far", Pose2{{3.0, 3.0}, 0.0})};
  demir::Team team{{robot("g", Pose2{{1.0, 1.0}, 0.0}, {"gripper"}), robot("n", Pose2{{1.0, 2.0}, 0.0})}};
  world_->setup(sc, team, 1);

  RobotCommand grip_far;
  grip_far.grip = RobotCommand::Grip::grip;
  grip_far.grip_object = "far";
  world_->command("g", grip_far);
  world_->step(kDt);
  EXPECT_EQ(world_->robot("g").held, "") << "gripped an item out of reach";

  RobotCommand grip = grip_far;
  grip.grip_object = "cup";
  world_->command("n", grip);
  world_->command("g", grip);
  world_->step(kDt);
  ASSERT_EQ(world_->robot("g").held, "cup");
  EXPECT_EQ(world_->robot("n").held, "") << "a robot without the gripper capability gripped";

  const double gap = demir::distance(world_->object_pose("cup")->position, world_->robot("g").pose.position);
  world_->command("g", drive(0.05, 0.0));
  run(*world_, 3.0);
  const auto carried = world_->object_pose("cup");
  ASSERT_TRUE(carried);
  EXPECT_NEAR(carried->position.x(), item.pose->position.x() + 0.15, 0.01) << "the item did not travel with the robot";
  EXPECT_NEAR(demir::distance(carried->position, world_->robot("g").pose.position), gap, 0.005);

  RobotCommand release;
  release.grip = RobotCommand::Grip::release;
  world_->command("g", release);
  world_->step(kDt);
  EXPECT_EQ(world_->robot("g").held, "");
  world_->command("g", drive(-0.05, 0.0));
  const Vec2 dropped = world_->object_pose("cup")->position;
  run(*world_, 1.0);
  EXPECT_LT(demir::distance(world_->object_pose("cup")->position, dropped), 0.01) << "the item followed after release";
  EXPECT_GT(demir::distance(world_->robot("g").pose.position, dropped), gap + 0.03);
}

TEST_F(WorldContract, CameraSeesAnObjectAhead) {
  DEMIR_NEED_SPATIAL();
  if (!features_.camera) GTEST_SKIP() << "plugin has no camera";
  demir::Scenario sc = arena();
  sc.objects = {small_item("mug", Pose2{{1.5, 2.5}, 0.0})};
  demir::Team team{{robot("eye", Pose2{{1.0, 2.5}, 0.0}, {"camera"}), robot("blind", Pose2{{1.0, 2.3}, 0.0})}};
  world_->setup(sc, team, 1);
  world_->step(kDt);
  const auto seen = world_->robot("eye").seen;
  ASSERT_EQ(seen.size(), 1u) << "the item 0.5 m straight ahead is not seen";
  EXPECT_EQ(seen[0].object, "mug");
  EXPECT_LT(demir::distance(seen[0].pose.position, {1.5, 2.5}), 0.01);
  EXPECT_TRUE(world_->robot("blind").seen.empty()) << "a robot without the camera capability saw";
}

// What a world does not claim it must not do either: validation lets a task type run wherever
// the features it declares are claimed, so a claim left out must mean the feature is absent.
TEST_F(WorldContract, UnclaimedFeaturesAreAbsent) {
  if (features_.spatial && features_.gripper && features_.camera && features_.proximity)
    GTEST_SKIP() << "plugin claims space, gripper, camera and proximity";
  demir::Scenario sc = arena();
  sc.objects = {small_item("cup", Pose2{{1.0 + kRadius + 0.03, 1.0}, 0.0})};  // within any gripper's reach, in view
  demir::Team team{{robot("r", Pose2{{1.0, 1.0}, 0.0}, {"gripper", "camera"})}};
  world_->setup(sc, team, 1);
  RobotCommand grip;
  grip.grip = RobotCommand::Grip::grip;
  grip.grip_object = "cup";
  world_->command("r", grip);
  world_->step(kDt);
  const auto s = world_->robot("r");
  EXPECT_TRUE(features_.gripper || s.held.empty()) << "gripped without claiming a gripper";
  EXPECT_TRUE(features_.camera || s.seen.empty()) << "saw an object without claiming a camera";
  EXPECT_TRUE(features_.proximity || s.proximity.empty()) << "has IR readings without claiming proximity sensors";
  if (!features_.spatial) {
    const Pose2 before = world_->robot("r").pose;
    world_->command("r", drive(0.05, 0.5));
    run(*world_, 2.0);
    const Pose2 after = world_->robot("r").pose;
    EXPECT_EQ(after.position, before.position) << "a robot moved in a world that claims no space";
    EXPECT_EQ(after.heading, before.heading) << "a robot turned in a world that claims no space";
  }
}

class HeavyBox : public WorldContract {
 protected:
  // Pushers line up behind the box, facing +x, and drive flat out for 20 s. Returns how far it went.
  double push_with(int robots) {
    demir::Scenario sc = arena();
    demir::WorldObject box;
    box.id = "heavy";
    box.kind = "box";
    box.size = {kHeavySide, kHeavySide};
    box.mass = kHeavyMass;
    box.friction = kHeavyFriction;
    box.pose = Pose2{{2.0, 2.5}, 0.0};
    sc.objects = {box};
    demir::Team team;
    const double x = 2.0 - kHeavySide / 2 - kRadius - 0.003;
    for (int i = 0; i < robots; ++i) {
      const double y = robots == 1 ? 2.5 : 2.5 + (i == 0 ? -1 : 1) * (kRadius + 0.005);
      team.robots.push_back(robot("p" + std::to_string(i), Pose2{{x, y}, 0.0}));
    }
    world_->setup(sc, team, 1);
    for (int k = 0; k < 2000; ++k) {
      for (const auto& r : team.robots) world_->command(r.id, drive(0.075, 0.0));
      world_->step(kDt);
    }
    return demir::distance(world_->object_pose("heavy")->position, box.pose->position);
  }
};

TEST_F(HeavyBox, OneRobotCannotMoveIt) {
  DEMIR_NEED_SPATIAL();
  if (!features_.pushing) GTEST_SKIP() << "plugin has no physical pushing";
  EXPECT_LT(push_with(1), 0.05);
}

TEST_F(HeavyBox, TwoRobotsCan) {
  DEMIR_NEED_SPATIAL();
  if (!features_.pushing) GTEST_SKIP() << "plugin has no physical pushing";
  EXPECT_GE(push_with(2), 0.5);
}

// Same seed, same commands: the same trajectories, bit for bit.
TEST_F(WorldContract, SameSeedSameTrajectories) {
  DEMIR_NEED_SPATIAL();
  demir::Scenario sc = arena();
  for (int i = 0; i < 4; ++i) {
    demir::WorldObject o;
    o.id = "o" + std::to_string(i);
    o.kind = i % 2 ? "box" : "item";
    o.size = i % 2 ? Vec2{0.1, 0.1} : Vec2{0.04, 0.04};
    o.mass = i % 2 ? 0.1 : 0.05;
    sc.objects.push_back(o);
  }
  demir::Team team;
  for (int i = 0; i < 12; ++i) team.robots.push_back(robot("r" + std::to_string(i), std::nullopt));
  auto trace = [&](std::uint64_t seed) {
    auto w = make();
    w->setup(sc, team, seed);
    std::vector<double> out;
    for (int k = 0; k < 300; ++k) {
      for (std::size_t i = 0; i < team.robots.size(); ++i)
        w->command(team.robots[i].id, drive(0.075, std::sin(0.05 * k + static_cast<double>(i))));
      w->step(kDt);
      if (k % 10 != 9) continue;  // the trajectory, sampled every 0.1 s
      for (const auto& r : team.robots) {
        const auto p = w->robot(r.id).pose;
        out.insert(out.end(), {p.position.x(), p.position.y(), p.heading});
      }
    }
    for (const auto& o : sc.objects) {
      const auto p = w->object_pose(o.id);
      out.insert(out.end(), {p->position.x(), p->position.y(), p->heading});
    }
    return out;
  };
  const auto a = trace(7), b = trace(7), c = trace(8);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];  // bitwise: == on doubles
  EXPECT_EQ(differ, 0u) << "of " << a.size() << " trajectory values, these differ between two runs";
  EXPECT_NE(a, c) << "a different seed should place things differently";
}

TEST_F(WorldContract, HundredRobotsStepWithoutBlowUp) {
  DEMIR_NEED_SPATIAL();
  demir::Team team;
  for (int i = 0; i < 100; ++i) team.robots.push_back(robot("r" + std::to_string(i), std::nullopt));
  world_->setup(arena(), team, 3);
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 100; ++i) world_->command(team.robots[static_cast<std::size_t>(i)].id, drive(0.075, (i % 3 - 1) * 0.8));
    world_->step(kDt);
  }
  for (const auto& r : team.robots) {
    const auto p = world_->robot(r.id).pose;
    ASSERT_TRUE(p.position.allFinite() && std::isfinite(p.heading)) << r.id;
    EXPECT_GE(p.position.minCoeff(), kRadius - 0.01) << r.id << " left the arena";
    EXPECT_LE(p.position.maxCoeff(), 5.0 - kRadius + 0.01) << r.id << " left the arena";
  }
}

TEST_F(WorldContract, LongStepsStayInsideTheArena) {
  // A runner may tick slowly (dt = 0.5 s); the world must stay sound, sub-stepping if it needs to.
  DEMIR_NEED_SPATIAL();
  demir::Team team;
  for (int i = 0; i < 30; ++i) team.robots.push_back(robot("r" + std::to_string(i), std::nullopt));
  world_->setup(arena(), team, 4);
  for (int k = 0; k < 40; ++k) {
    for (const auto& r : team.robots) world_->command(r.id, drive(0.075, 0.5));
    world_->step(0.5);
  }
  EXPECT_NEAR(world_->time(), 20.0, 1e-9);
  for (const auto& r : team.robots) {
    const auto p = world_->robot(r.id).pose;
    ASSERT_TRUE(p.position.allFinite() && std::isfinite(p.heading)) << r.id;
    EXPECT_GE(p.position.minCoeff(), kRadius - 0.01) << r.id << " left the arena";
    EXPECT_LE(p.position.maxCoeff(), 5.0 - kRadius + 0.01) << r.id << " left the arena";
  }
}

TEST_F(WorldContract, DisabledRobotStops) {
  DEMIR_NEED_SPATIAL();
  demir::Team team{{robot("r", Pose2{{1.0, 1.0}, 0.0})}};
  world_->setup(arena(), team, 1);
  world_->command("r", drive(0.05, 0.0));
  run(*world_, 1.0);
  world_->disable("r");
  run(*world_, 0.5);
  const Vec2 p = world_->robot("r").pose.position;
  world_->command("r", drive(0.05, 0.0));
  run(*world_, 1.0);
  EXPECT_FALSE(world_->robot("r").alive);
  EXPECT_LT(demir::distance(world_->robot("r").pose.position, p), 1e-3);
}

TEST_F(WorldContract, RemovedObjectIsGone) {
  DEMIR_NEED_SPATIAL();
  demir::Scenario sc = arena();
  demir::WorldObject o;
  o.id = "lost";
  o.kind = "item";
  o.pose = Pose2{{1.0, 1.0}, 0.0};
  sc.objects = {o};
  world_->setup(sc, demir::Team{{robot("r", Pose2{{2.0, 2.0}, 0.0})}}, 1);
  ASSERT_TRUE(world_->object_pose("lost"));
  world_->remove_object("lost");
  world_->step(kDt);
  EXPECT_FALSE(world_->object_pose("lost"));
}

TEST_F(WorldContract, BadInputIsRefusedNotCrashed) {
  world_->setup(arena(), demir::Team{{robot("r", Pose2{{2.0, 2.0}, 0.0})}}, 1);
  // The interface does not fix the exception type for these (InputError is what box2d and ode
  // throw); what the contract requires is a refusal that a caller can catch.
  EXPECT_THROW((void)world_->robot("nobody"), std::exception);
  EXPECT_THROW(world_->command("nobody", drive()), std::exception);
  EXPECT_THROW(world_->step(-1.0), std::exception);
  EXPECT_THROW(world_->step(std::nan("")), std::exception);
  // A non-finite command may be refused (thrown) or ignored, but must not poison the world.
  try {
    world_->command("r", drive(std::nan(""), std::numeric_limits<double>::infinity()));
  } catch (const std::exception&) {
  }
  world_->step(kDt);
  const auto p = world_->robot("r").pose;
  EXPECT_TRUE(p.position.allFinite() && std::isfinite(p.heading)) << "a non-finite command must not poison the world";
  EXPECT_FALSE(world_->object_pose("nothing"));
}

TEST_F(WorldContract, OverfullArenaIsAnInputError) {
  DEMIR_NEED_SPATIAL();
  demir::Scenario sc;
  sc.arena = {0.3, 0.3};
  demir::Team team;
  for (int i = 0; i < 50; ++i) team.robots.push_back(robot("r" + std::to_string(i), std::nullopt));
  EXPECT_THROW(world_->setup(sc, team, 1), demir::InputError);
}

DEMIR_PARAMS_CONTRACT_TESTS(WorldParams, demir::plugin::Kind::world_model)

}  // namespace

DEMIR_CONTRACT_MAIN("demir_world_contract")
