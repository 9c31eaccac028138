// The shipped task types' state text (demir/execution/saved_state.hpp): what SavedStateWriter
// writes, SavedState reads back exactly, doubles bit for bit in their shortest form.
#include <demir/execution/saved_state.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace {

TEST(SavedStateText, WrittenValuesReadBackExactly) {
  const double worked = 0.1 + 0.2;  // 0.30000000000000004: needs all its digits
  const std::string text =
      demir::SavedStateWriter().number("worked", worked).flag("in_place", true).count("next", 12).str();
  EXPECT_EQ(text, "worked=0.30000000000000004;in_place=1;next=12");
  demir::SavedState s(text);
  EXPECT_EQ(s.number("worked"), worked);
  EXPECT_TRUE(s.flag("in_place"));
  EXPECT_EQ(s.count("next"), 12);
  EXPECT_TRUE(s.ok());
}

TEST(SavedStateText, NumbersAreShortAndExact) {
  EXPECT_EQ(demir::SavedStateWriter().number("t", 3.0).str(), "t=3");
  EXPECT_EQ(demir::SavedStateWriter().number("t", 0.05).str(), "t=0.05");
  EXPECT_EQ(demir::SavedStateWriter().number("t", -1.0).flag("f", false).str(), "t=-1;f=0");
  for (const double v : {1e-300, 123456.789, std::numeric_limits<double>::max(), 2.0 / 3.0}) {
    demir::SavedState s(demir::SavedStateWriter().number("v", v).str());
    EXPECT_EQ(s.number("v"), v);
    EXPECT_TRUE(s.ok());
  }
}

TEST(SavedStateText, AnUnreadOrMissingKeyIsNotOk) {
  const std::string text = demir::SavedStateWriter().number("a", 1).number("b", 2).str();
  demir::SavedState unread(text);
  EXPECT_EQ(unread.number("a"), 1.0);
  EXPECT_FALSE(unread.ok());  // b was left unread: a state some other version wrote
  demir::SavedState missing(text);
  (void)missing.number("a"), (void)missing.number("b"), (void)missing.number("c");
  EXPECT_FALSE(missing.ok());
}

}  // namespace
