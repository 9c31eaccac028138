// The staffing module against brute force on random small cases: the most places filled, the
// assignment it reports, the grouped form, and the auctioneer's choice (the best complete
// choice in rank order).
#include <demir/staffing/staffing.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <numeric>
#include <random>

using namespace demir::staffing;

namespace {

struct Case {
  std::vector<int> counts;
  std::vector<SlotRow> robots;
};

Case random_case(std::mt19937& rng) {
  Case c;
  const int slots = std::uniform_int_distribution<int>(1, 3)(rng);
  const int robots = std::uniform_int_distribution<int>(0, 6)(rng);
  for (int k = 0; k < slots; ++k) c.counts.push_back(std::uniform_int_distribution<int>(0, 2)(rng));
  for (int r = 0; r < robots; ++r)
    c.robots.push_back(std::uniform_int_distribution<SlotRow>(0, (SlotRow{1} << slots) - 1)(rng));
  return c;
}

// Every way to give each robot a slot it fits or none, within the counts: the most placed.
int brute_max(const std::vector<int>& counts, const std::vector<SlotRow>& robots) {
  std::vector<int> left = counts;
  std::function<int(std::size_t)> go = [&](std::size_t r) -> int {
    if (r == robots.size()) return 0;
    int best = go(r + 1);
    for (std::size_t k = 0; k < left.size(); ++k)
      if ((robots[r] >> k & 1) && left[k] > 0) {
        --left[k];
        best = std::max(best, 1 + go(r + 1));
        ++left[k];
      }
    return best;
  };
  return go(0);
}

int total(const std::vector<int>& counts) { return std::accumulate(counts.begin(), counts.end(), 0); }

// The auctioneer's choice by definition: the kept robots hold as many places as they can; then
// the first complete choice of candidates, comparing choices by their rank positions in order.
std::optional<std::vector<std::size_t>> brute_choose(const std::vector<int>& counts, const std::vector<SlotRow>& keep,
                                                     const std::vector<SlotRow>& ranked) {
  const int held = std::min(brute_max(counts, keep), total(counts));
  const std::size_t more = static_cast<std::size_t>(total(counts) - held);
  if (more == 0) return std::vector<std::size_t>{};
  if (more > ranked.size()) return std::nullopt;
  // Subsets of `more` positions in lexicographic order: the first that completes the places.
  std::vector<std::size_t> pick(more);
  std::iota(pick.begin(), pick.end(), std::size_t{0});
  for (;;) {
    std::vector<SlotRow> all = keep;
    for (const std::size_t i : pick) all.push_back(ranked[i]);
    if (brute_max(counts, all) == total(counts)) return pick;
    std::size_t i = more;
    while (i > 0 && pick[i - 1] == ranked.size() - more + (i - 1)) --i;
    if (i == 0) return std::nullopt;
    ++pick[i - 1];
    for (std::size_t j = i; j < more; ++j) pick[j] = pick[j - 1] + 1;
  }
}

TEST(Staffing, MaxFilledEqualsBruteForceOnTwentyThousandRandomCases) {
  std::mt19937 rng(20261216);
  int versatile = 0;  // cases where some robot fits two slots: the flow graph, not the fast path
  for (int i = 0; i < 20000; ++i) {
    const Case c = random_case(rng);
    const int expected = brute_max(c.counts, c.robots);
    ASSERT_EQ(max_filled(c.counts, c.robots), expected) << "case " << i;
    ASSERT_EQ(can_fill(c.counts, c.robots), expected == total(c.counts)) << "case " << i;
    for (const SlotRow r : c.robots) versatile += std::popcount(r) > 1;
  }
  EXPECT_GT(versatile, 10000);
}

TEST(Staffing, AssignmentIsValidAndMaximum) {
  std::mt19937 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const Case c = random_case(rng);
    const Assignment a = assign(c.counts, c.robots);
    ASSERT_EQ(a.slot_of.size(), c.robots.size());
    ASSERT_EQ(a.places, total(c.counts));
    std::vector<int> used(c.counts.size(), 0);
    int placed = 0;
    for (std::size_t r = 0; r < c.robots.size(); ++r) {
      const int k = a.slot_of[r];
      if (k < 0) continue;
      ASSERT_TRUE(c.robots[r] >> k & 1) << "case " << i << ": robot " << r << " does not fit slot " << k;
      ++used[static_cast<std::size_t>(k)];
      ++placed;
    }
    for (std::size_t k = 0; k < c.counts.size(); ++k) ASSERT_LE(used[k], c.counts[k]) << "case " << i;
    ASSERT_EQ(placed, a.filled);
    ASSERT_EQ(a.filled, brute_max(c.counts, c.robots)) << "case " << i;
    ASSERT_EQ(a.complete(), a.filled == a.places);
  }
}

TEST(Staffing, GroupedFormEqualsTheRobotsItStandsFor) {
  std::mt19937 rng(11);
  for (int i = 0; i < 10000; ++i) {
    const Case c = random_case(rng);
    std::vector<SlotRow> rows, expanded;
    std::vector<int> sizes;
    for (const SlotRow r : c.robots) {
      const int n = std::uniform_int_distribution<int>(0, 3)(rng);
      rows.push_back(r);
      sizes.push_back(n);
      expanded.insert(expanded.end(), static_cast<std::size_t>(n), r);
    }
    ASSERT_EQ(max_filled(c.counts, rows, sizes), brute_max(c.counts, expanded)) << "case " << i;
  }
}

TEST(Staffing, ChooseIsTheBestCompleteChoiceInRankOrder) {
  std::mt19937 rng(3);
  int complete = 0, impossible = 0;
  for (int i = 0; i < 10000; ++i) {
    const Case c = random_case(rng);
    const std::size_t kept = std::uniform_int_distribution<std::size_t>(0, std::min<std::size_t>(2, c.robots.size()))(rng);
    const std::vector<SlotRow> keep(c.robots.begin(), c.robots.begin() + static_cast<std::ptrdiff_t>(kept));
    const std::vector<SlotRow> ranked(c.robots.begin() + static_cast<std::ptrdiff_t>(kept), c.robots.end());
    const auto got = choose(c.counts, keep, ranked);
    const auto want = brute_choose(c.counts, keep, ranked);
    ASSERT_EQ(got.has_value(), want.has_value()) << "case " << i;
    if (!got) {
      ++impossible;
      continue;
    }
    ++complete;
    ASSERT_EQ(*got, *want) << "case " << i;
  }
  EXPECT_GT(complete, 2000);
  EXPECT_GT(impossible, 2000);
}

// The case: slots [x] and [y]; r1 has x and y, r2 only x. Greedy slot-by-slot filling
// gave x to r1 and left y empty when r1 came first; the matching gives y to r1.
TEST(Staffing, VersatileRobotTakesTheSlotOnlyItCanFillInEitherOrder) {
  const std::vector<int> counts{1, 1};
  const SlotRow x = slot_bit(0), y = slot_bit(1);
  for (const auto& team : {std::vector<SlotRow>{x | y, x}, std::vector<SlotRow>{x, x | y}}) {
    EXPECT_TRUE(can_fill(counts, team));
    EXPECT_EQ(max_filled(counts, team), 2);
    const auto a = assign(counts, team);
    ASSERT_TRUE(a.complete());
    const std::size_t versatile = team[0] == (x | y) ? 0 : 1;
    EXPECT_EQ(a.slot_of[versatile], 1);
    EXPECT_EQ(a.slot_of[1 - versatile], 0);
    const auto c = choose(counts, {}, team);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(*c, (std::vector<std::size_t>{0, 1}));
  }
}

TEST(Staffing, KeptMembersHoldTheirPlacesAndExtrasStay) {
  const SlotRow x = slot_bit(0), y = slot_bit(1);
  // Two kept robots fit only x, which has one place: one holds it, the other is an extra; the
  // candidate fitting y completes the coalition.
  const auto c = choose({1, 1}, {x, x}, {x, y});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, (std::vector<std::size_t>{1}));
  // Nothing more is needed when the kept members fill every place.
  EXPECT_EQ(choose({1, 1}, {x, y}, {x, y}), std::vector<std::size_t>{});
  EXPECT_EQ(choose({1, 1}, {x}, {x}), std::nullopt);
}

TEST(Staffing, ZeroCountSlotsAndEmptyTeams) {
  EXPECT_TRUE(can_fill({0, 0}, {}));
  EXPECT_FALSE(can_fill({1}, {}));
  EXPECT_EQ(max_filled({0, 2}, {slot_bit(0), slot_bit(0)}), 0);
  EXPECT_EQ(choose({0}, {}, {slot_bit(0)}), std::vector<std::size_t>{});
}

}  // namespace
