#include <demir/control/placement.hpp>
#include <demir/control/robot_model.hpp>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace {

using demir::control::RobotModel;

demir::Params yaml(const std::string& text) { return demir::Params(YAML::Load(text), "test.yaml"); }

TEST(RobotModel, DefaultsAreTheKheperaII) {
  const RobotModel m = RobotModel::from_params(demir::Params{});
  EXPECT_DOUBLE_EQ(m.wheel_radius, 0.0075);
  EXPECT_DOUBLE_EQ(m.axle, 0.053);
  // 10 rad/s on both wheels is the 0.075 m/s the mission model assumes.
  auto [v, w] = m.body(m.wheels(1.0, 0.0));
  EXPECT_NEAR(v, 0.075, 1e-12);
  EXPECT_NEAR(w, 0.0, 1e-12);
}

TEST(RobotModel, WheelClampKeepsTheTurnRadius) {
  const RobotModel m;
  auto [v, w] = m.body(m.wheels(0.2, 2.0));  // radius 0.1 m asked, both wheels over the limit
  EXPECT_NEAR(v / w, 0.1, 1e-12);
  const auto wh = m.wheels(0.2, 2.0);
  EXPECT_NEAR(std::max(std::abs(wh.left), std::abs(wh.right)), 10.0, 1e-12);
}

TEST(RobotModel, AchievableCapsAtMaxSpeedAndIgnoresNonFinite) {
  const RobotModel m;
  demir::RobotCommand c;
  c.linear = 0.07;
  c.angular = 0.7;
  auto [v, w] = m.achievable(c, 0.035);
  EXPECT_NEAR(v, 0.035, 1e-12);
  EXPECT_NEAR(w, 0.35, 1e-12);
  c.linear = std::nan("");
  c.angular = 1.0;
  auto [v2, w2] = m.achievable(c, 0.075);
  EXPECT_EQ(v2, 0.0);
  EXPECT_NEAR(w2, 1.0, 1e-12);
}

TEST(RobotModel, BadParamsAreInputErrorsWithTheirLocation) {
  try {
    (void)RobotModel::from_params(yaml("axle: 0\n"));
    FAIL() << "axle 0 accepted";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("axle"), std::string::npos);
  }
  EXPECT_THROW((void)RobotModel::from_params(yaml("max_force: -1\n")), demir::InputError);
  EXPECT_THROW((void)RobotModel::from_params(yaml("camera_fov: 7\n")), demir::InputError);
  EXPECT_THROW((void)RobotModel::from_params(yaml("ir_range: abc\n")), demir::InputError);
}

TEST(RobotModel, AMaxSpeedTheWheelsCannotReachIsRefusedAtTheRobot) {
  RobotModel m;
  demir::RobotSpec r;
  r.id = "r2";
  r.where = {"team.yaml", 4, 5};
  EXPECT_NEAR(m.top_speed(), 0.075, 1e-12);
  EXPECT_NO_THROW(m.check_speed(r));  // the default 0.075 m/s is exactly 10 rad/s × 7.5 mm
  r.max_speed = 0.0751;
  try {
    m.check_speed(r);
    FAIL() << "0.0751 m/s accepted with wheels that reach 0.075 m/s";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().column, 5);
    EXPECT_NE(e.message().find("robot 'r2': max_speed 0.0751 m/s is above what this world's wheels allow, 0.075 m/s"),
              std::string::npos)
        << e.message();
  }
  m.max_wheel_speed = 20.0;  // faster wheels reach it
  EXPECT_NO_THROW(m.check_speed(r));
}

TEST(RobotModel, PushersNeededMatchesTheHeavyBoxCalibration) {
  const RobotModel m;
  // The contract's heavy box: one robot fails, two succeed (checked on the engines).
  EXPECT_EQ(m.pushers_needed(0.5, 0.15), 2);
  EXPECT_EQ(m.pushers_needed(0.05, 0.5), 1);
  EXPECT_EQ(m.pushers_needed(2.0, 0.3), 15);  // 5.89 N · 1.2 / 0.5 N = 14.1
  RobotModel strong;
  strong.max_force = 1.0;
  EXPECT_EQ(strong.pushers_needed(0.5, 0.15), 1);
}

TEST(RobotModel, GripNeedsReachAndFacing) {
  const RobotModel m;
  const demir::Pose2 r{{0, 0}, 0};
  EXPECT_TRUE(m.can_grip(r, 0.035, {0.035 + 0.02 + 0.02, 0}, 0.02));
  EXPECT_FALSE(m.can_grip(r, 0.035, {0.035 + 0.02 + 0.04, 0}, 0.02)) << "beyond reach";
  EXPECT_FALSE(m.can_grip(r, 0.035, {-0.07, 0}, 0.02)) << "behind the robot";
}

TEST(RobotModel, CameraSeesInsideItsConeAndRange) {
  const RobotModel m;
  const demir::Pose2 r{{0, 0}, M_PI / 2};
  EXPECT_TRUE(m.sees(r, {0.1, 0.5}));
  EXPECT_FALSE(m.sees(r, {0.5, 0.1})) << "outside the 60° field of view";
  EXPECT_FALSE(m.sees(r, {0.0, 1.5})) << "beyond range";
}

TEST(Placer, SameSeedSamePlacesNoOverlapInsideArena) {
  demir::Scenario sc;
  sc.obstacles.push_back({{2.5, 2.5}, {1.0, 1.0}, 0.0});
  auto place = [&](std::uint64_t seed) {
    demir::control::Placer p(sc, seed, 0.02);
    std::vector<demir::Pose2> out;
    for (int i = 0; i < 200; ++i) out.push_back(p.place(0.035, "r"));
    return out;
  };
  const auto a = place(5), b = place(5), c = place(6);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].heading, b[i].heading);
    EXPECT_GE(a[i].position.minCoeff(), 0.035);
    EXPECT_LE(a[i].position.maxCoeff(), 5.0 - 0.035);
    const demir::Vec2 off = (a[i].position - demir::Vec2{2.5, 2.5}).cwiseAbs();
    EXPECT_TRUE(off.x() >= 0.5 + 0.035 || off.y() >= 0.5 + 0.035) << "placed inside the obstacle";
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(demir::distance(a[i].position, a[j].position), 0.07 + 0.02);
  }
  EXPECT_NE(a[0].position, c[0].position);
}

TEST(Placer, UniformIsInUnitIntervalAndSpread) {
  demir::Scenario sc;
  demir::control::Placer p(sc, 1);
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = p.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 0.01);
  EXPECT_GT(hi, 0.99);
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}

TEST(Placer, CrowdedArenaIsAnInputError) {
  demir::Scenario sc;
  sc.arena = {0.3, 0.3};
  demir::control::Placer p(sc, 1);
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i) (void)p.place(0.035, "robot");
      },
      demir::InputError);
  demir::control::Placer q(sc, 1);
  EXPECT_THROW((void)q.place(0.2, "big"), demir::InputError);
}

}  // namespace
