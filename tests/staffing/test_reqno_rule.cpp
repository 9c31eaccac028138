// The one rule for a reqno changed at run time: places go to, and come from, the most general
// slot first.
#include <demir/staffing/reqno_rule.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace demir;
using namespace demir::staffing;

namespace {

TEST(ReqnoRule, AnIncreaseGoesToTheMostGeneralSlot) {
  // generality: slot 0 has two capabilities, slot 1 one, slot 2 one: slot 1 is the first of the
  // most general.
  EXPECT_EQ(counts_for_reqno({1, 1, 1}, {2, 1, 1}, 5), (std::vector<int>{1, 3, 1}));
  EXPECT_EQ(counts_for_reqno({2}, {1}, 4), (std::vector<int>{4}));
}

TEST(ReqnoRule, ADecreaseDrainsTheMostGeneralSlotsFirst) {
  EXPECT_EQ(counts_for_reqno({1, 2, 1}, {2, 1, 1}, 2), (std::vector<int>{1, 0, 1}));
  EXPECT_EQ(counts_for_reqno({1, 2, 1}, {2, 1, 1}, 1), (std::vector<int>{1, 0, 0}));
  EXPECT_EQ(counts_for_reqno({1, 2, 1}, {2, 1, 1}, 0), (std::vector<int>{0, 0, 0}));
}

TEST(ReqnoRule, CountsAlwaysSumToTheReqnoAndStayNonNegative) {
  std::mt19937 rng(5);
  for (int i = 0; i < 5000; ++i) {
    const auto n = std::uniform_int_distribution<std::size_t>(1, 4)(rng);
    std::vector<int> counts(n);
    std::vector<std::size_t> generality(n);
    for (std::size_t k = 0; k < n; ++k) {
      counts[k] = std::uniform_int_distribution<int>(0, 3)(rng);
      generality[k] = std::uniform_int_distribution<std::size_t>(0, 3)(rng);
    }
    const int reqno = std::uniform_int_distribution<int>(0, 12)(rng);
    const auto got = counts_for_reqno(counts, generality, reqno);
    ASSERT_EQ(std::accumulate(got.begin(), got.end(), 0), reqno) << i;
    const std::size_t general = static_cast<std::size_t>(
        std::min_element(generality.begin(), generality.end()) - generality.begin());  // the first of the most general
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_GE(got[k], 0) << i;
      // An increase changes only that slot; a decrease never raises a count.
      if (reqno >= std::accumulate(counts.begin(), counts.end(), 0)) {
        if (k != general) {
          ASSERT_EQ(got[k], counts[k]) << i;
        }
      } else {
        ASSERT_LE(got[k], counts[k]) << i;
      }
    }
  }
}

TEST(ReqnoRule, SlotsKeepTheirCapabilitiesAndPositions) {
  Slot grip{{"gripper", "push"}, 1, {}}, push{{"push"}, 1, {}};
  const auto s = slots_for_reqno({grip, push}, 4);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].capabilities, grip.capabilities);
  EXPECT_EQ(s[0].count, 1);
  EXPECT_EQ(s[1].count, 3);
}

}  // namespace
