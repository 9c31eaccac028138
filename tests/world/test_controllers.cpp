// The controllers on a trivial unicycle: their logic alone. tests/world/test_engines.cpp drives
// the same controllers on Box2D and ODE.
#include "unicycle.hpp"

#include <demir/control/cover_region.hpp>
#include <demir/control/follow_path.hpp>
#include <demir/control/go_to_pose.hpp>
#include <demir/control/push_object.hpp>

#include <gtest/gtest.h>

namespace {

using demir::Pose2;
using demir::Vec2;
using demir::test::Unicycle;
namespace control = demir::control;

constexpr double kDt = 0.01;

// Steps until done or `seconds` pass; returns the simulated time used.
double run(control::Controller& c, Unicycle& u, double seconds) {
  double t = 0;
  while (!c.done() && t < seconds) {
    u.step(c.step(u.state()), kDt);
    t += kDt;
  }
  return t;
}

TEST(GoToPose, ReachesPositionAndHeading) {
  Unicycle u;
  u.pose = {{0, 0}, M_PI};  // facing away
  control::GoToPose go({1.0, 0.5}, M_PI / 2);
  const double t = run(go, u, 60);
  ASSERT_TRUE(go.done()) << "not there after 60 s: at " << u.pose.position.transpose();
  EXPECT_LT(demir::distance(u.pose.position, {1.0, 0.5}), 0.02 + 1e-9);
  EXPECT_LT(std::abs(demir::wrap_angle(u.pose.heading - M_PI / 2)), 0.05 + 1e-9);
  EXPECT_LT(t, 1.118 / 0.075 + 10) << "took far longer than the straight-line time";
  EXPECT_EQ(go.step(u.state()).linear, 0.0) << "a finished controller commands nothing";
}

TEST(GoToPose, AvoidsAnObstacleOnTheWay) {
  Unicycle u;
  u.pose = {{0, 0}, 0};
  u.discs.push_back({{0.5, 0.01}, 0.05});
  control::GoToPose go({1.0, 0.0});
  run(go, u, 60);
  EXPECT_TRUE(go.done());
  EXPECT_GT(u.min_clearance, 0.0) << "drove into the obstacle";
}

TEST(GoToPose, WithoutAvoidanceItHitsTheSameObstacle) {
  // The counter-test: the obstacle is really in the way, so the avoidance above did something.
  Unicycle u;
  u.pose = {{0, 0}, 0};
  u.discs.push_back({{0.5, 0.01}, 0.05});
  control::GoToPoseOptions o;
  o.avoid = false;
  control::GoToPose go({1.0, 0.0}, std::nullopt, o);
  run(go, u, 60);
  EXPECT_LT(u.min_clearance, 0.0);
}

TEST(FollowPath, PassesEveryWaypointInOrder) {
  Unicycle u;
  u.pose = {{0, 0}, 0};
  const std::vector<Vec2> path{{0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  control::FollowPath f(path);
  std::vector<double> closest(path.size(), 1e9);
  double t = 0;
  while (!f.done() && t < 120) {
    u.step(f.step(u.state()), kDt);
    for (std::size_t i = 0; i < path.size(); ++i) closest[i] = std::min(closest[i], demir::distance(u.pose.position, path[i]));
    t += kDt;
  }
  ASSERT_TRUE(f.done());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_LT(closest[i], 0.05 + 1e-9) << "waypoint " << i;
  EXPECT_LT(demir::distance(u.pose.position, path.back()), 0.02 + 1e-9);
}

TEST(CoverRegion, LanesAreBoustrophedonAndCoverTheRegion) {
  const auto w = control::CoverRegion::lanes({1, 1}, {1.0, 0.6}, 0.1, 0.05);
  ASSERT_EQ(w.size() % 2, 0u);
  const std::size_t lanes = w.size() / 2;
  EXPECT_EQ(lanes, 6u) << "0.5 m of lanes at 0.1 m spacing";
  for (std::size_t k = 0; k < lanes; ++k) {
    EXPECT_EQ(w[2 * k].y(), w[2 * k + 1].y());
    const bool forward = w[2 * k].x() < w[2 * k + 1].x();
    EXPECT_EQ(forward, k % 2 == 0) << "lane " << k << " does not alternate";
    if (k) {
      EXPECT_LE(w[2 * k].y() - w[2 * k - 1].y(), 0.1 + 1e-12);
    }
  }
  EXPECT_NEAR(w.front().y(), 0.75, 1e-12);
  EXPECT_NEAR(w.back().y(), 1.25, 1e-12);
  EXPECT_THROW((void)control::CoverRegion::lanes({1, 1}, {1, 1}, 0.0, 0.05), demir::InputError);
}

TEST(CoverRegion, RobotSweepsEveryCellOfTheRegion) {
  Unicycle u;
  u.pose = {{0.2, 0.2}, 0};
  control::CoverRegion c({1, 1}, {0.6, 0.4}, 0.1);
  // A 5 cm grid: every cell centre must come within one lane's half-spacing of the robot's path.
  std::vector<Vec2> cells;
  for (double x = 0.75; x <= 1.25 + 1e-9; x += 0.05)
    for (double y = 0.85; y <= 1.15 + 1e-9; y += 0.05) cells.emplace_back(x, y);
  std::vector<double> near(cells.size(), 1e9);
  double t = 0;
  while (!c.done() && t < 300) {
    u.step(c.step(u.state()), kDt);
    for (std::size_t i = 0; i < cells.size(); ++i) near[i] = std::min(near[i], demir::distance(u.pose.position, cells[i]));
    t += kDt;
  }
  ASSERT_TRUE(c.done());
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_LT(near[i], 0.05 + 0.03) << "cell " << cells[i].transpose();
}

// The pushed object, for the unicycle: a disc shoved ahead when the robot touches it.
struct ShovedDisc {
  Vec2 c;
  double r;
  void update(const Unicycle& u) {
    const Vec2 d = c - u.pose.position;
    const double gap = d.norm() - r - u.radius;
    if (gap < 0) c += d.normalized() * (-gap);
  }
};

TEST(PushObject, GoesBehindThenPushesToTheGoal) {
  Unicycle u;
  u.pose = {{1.2, 1.0}, M_PI / 2};  // starts on the wrong side of the object
  ShovedDisc obj{{1.0, 1.0}, 0.05};
  control::PushOptions o;
  o.object_half = 0.05;
  control::PushObject push({0.4, 1.3}, o);
  double t = 0;
  bool pushed = false;
  while (!push.done() && t < 200) {
    push.observe({obj.c, 0});
    u.step(push.step(u.state()), kDt);
    obj.update(u);
    pushed = pushed || push.phase() == control::PushObject::Phase::push;
    t += kDt;
  }
  ASSERT_TRUE(push.done()) << "object at " << obj.c.transpose() << " after " << t << " s";
  EXPECT_TRUE(pushed);
  EXPECT_LT(demir::distance(obj.c, {0.4, 1.3}), 0.05 + 1e-9);
}

TEST(PushObject, WithoutAnObservationItWaits) {
  Unicycle u;
  control::PushObject push({1, 1});
  const auto c = push.step(u.state());
  EXPECT_EQ(c.linear, 0.0);
  EXPECT_EQ(c.angular, 0.0);
  EXPECT_FALSE(push.done());
}

}  // namespace
