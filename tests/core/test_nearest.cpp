// The typo suggestions every "did you mean" message relies on.
#include <demir/core/error.hpp>

#include <gtest/gtest.h>

TEST(Nearest, SuggestsOneEditAwayForShortWords) {
  EXPECT_EQ(demir::nearest("gp", {"gpr", "ideal"}), "gpr");
  EXPECT_EQ(demir::nearest("gpt", {"gpr", "ideal"}), "gpr");
}

TEST(Nearest, DoesNotSuggestUnrelatedShortIds) {
  EXPECT_EQ(demir::nearest("zz", {"a", "b"}), "");
  EXPECT_EQ(demir::nearest("box", {"ode"}), "");
}

TEST(Nearest, AllowsAThirdOfALongWordToDiffer) {
  EXPECT_EQ(demir::nearest("heartbeat_perod", {"heartbeat_period", "failure_timeout"}), "heartbeat_period");
  EXPECT_EQ(demir::nearest("kinematik", {"kinematic", "abstract"}), "kinematic");
  EXPECT_EQ(demir::nearest("transport", {"time_step", "seed"}), "");
}

TEST(Nearest, TiesGoToTheAlphabeticallyFirst) {
  EXPECT_EQ(demir::nearest("cat", {"cot", "bat"}), "bat");
}

TEST(EditDistance, IsLevenshtein) {
  EXPECT_EQ(demir::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(demir::edit_distance("", "abc"), 3u);
  EXPECT_EQ(demir::edit_distance("same", "same"), 0u);
}
