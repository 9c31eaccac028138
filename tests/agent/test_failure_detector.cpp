// The failure detector (agent/failure_detector.hpp): a loss-free radio keeps failure_timeout; a
// lossy one waits for as many keepalives as make a false presumption rarer than
// kFalsePresumption; outages and reordering are not loss; the team's estimate covers a link
// with few samples; a crash is still noticed within the cap.
#include <demir/agent/failure_detector.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using demir::agent::FailureDetector;

constexpr double kTimeout = 5.0, kKeepalive = 1.0, kDelay = 1.5;

// `robot` broadcasts 1..n, of which every one with (k % 10) < lost_in_ten is lost.
void hear(FailureDetector& d, int robot, std::uint64_t n, int lost_in_ten) {
  for (std::uint64_t k = 1; k <= n; ++k)
    if (static_cast<int>(k % 10) >= lost_in_ten) d.heard(robot, k, false);
}

TEST(FailureDetector, ALossFreeRadioKeepsTheConfiguredTimeout) {
  FailureDetector d(3, kTimeout, kKeepalive, kDelay);
  EXPECT_EQ(d.timeout(1), kTimeout) << "nothing heard yet";
  hear(d, 1, 100, 0);
  hear(d, 2, 100, 0);
  EXPECT_EQ(d.loss(1), 0.0);
  EXPECT_EQ(d.timeout(1), kTimeout);
}

TEST(FailureDetector, AtThirtyPercentLossItWaitsUntilLosingEveryKeepaliveIsRarerThanTheBound) {
  FailureDetector d(3, kTimeout, kKeepalive, kDelay);
  hear(d, 1, 200, 3);
  hear(d, 2, 200, 3);
  EXPECT_NEAR(d.loss(1), 0.3, 0.02);
  const double t = d.timeout(1);
  // The keepalives that fall into the silence, all of them lost:
  const double periods = std::floor((t - kDelay) / kKeepalive);
  EXPECT_LE(std::pow(d.loss(1), periods), FailureDetector::kFalsePresumption);
  EXPECT_GT(std::pow(d.loss(1), periods - 1), FailureDetector::kFalsePresumption) << "and not a period longer";
  EXPECT_GT(t, 3 * kTimeout);
  EXPECT_LE(t, d.max_timeout());
}

TEST(FailureDetector, AnOutageIsNotLoss) {
  FailureDetector d(3, kTimeout, kKeepalive, kDelay);
  hear(d, 1, 40, 0);
  d.heard(1, 500, true);  // heard again after it was presumed failed: 459 broadcasts missed
  d.heard(1, 501, false);
  EXPECT_EQ(d.loss(1), 0.0);
  EXPECT_EQ(d.timeout(1), kTimeout);
}

TEST(FailureDetector, AReorderedBroadcastIsNotCountedLost) {
  FailureDetector d(3, kTimeout, kKeepalive, kDelay);
  for (std::uint64_t k : {1, 2, 4, 3, 5, 7, 6, 8})
    d.heard(1, k, false);
  EXPECT_EQ(d.loss(1), 0.0);
}

TEST(FailureDetector, ALinkHeardOnlyOnceIsJudgedByTheTeamsLoss) {
  FailureDetector d(4, kTimeout, kKeepalive, kDelay);
  hear(d, 1, 200, 3);
  d.heard(2, 1, false);  // one sample: no loss seen on its own link
  EXPECT_NEAR(d.loss(2), 0.3, 0.02);
  EXPECT_EQ(d.timeout(2), d.timeout(1));
}

TEST(FailureDetector, AlmostEverythingLostStillEndsAtTheCap) {
  FailureDetector d(2, kTimeout, kKeepalive, kDelay);
  hear(d, 1, 300, 9);
  EXPECT_EQ(d.timeout(1), d.max_timeout());
  EXPECT_EQ(d.max_timeout(), FailureDetector::kMaxTimeoutFactor * kTimeout);
}

}  // namespace
