// The .sm parser on real instances, and on malformed copies: each refusal names the line.
#include "data_files.hpp"

#include <demir/psplib/instance.hpp>
#include <demir/psplib/optimum.hpp>

#include <gtest/gtest.h>

#include <regex>

namespace {

using demir::psplib::parse_psplib;
using demir::test::data_path;
using demir::test::read_text;

const std::string kGood = read_text(data_path("j301_1.sm"));

demir::psplib::Instance parse_text(const std::string& text) {
  std::istringstream in(text);
  return parse_psplib(in, "bad.sm");
}

// Replaces the first occurrence of `from` (which must exist) in the good file.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The refusal of `text`: its line and message.
struct Refusal {
  int line{-1};
  int column{-1};
  std::string message;
};
Refusal refusal(const std::string& text) {
  try {
    parse_text(text);
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().file, "bad.sm");
    return {e.where().line, e.where().column, e.message()};
  }
  ADD_FAILURE() << "accepted a malformed file";
  return {};
}

TEST(PsplibParser, ReadsJ301_1) {
  const auto inst = demir::psplib::parse_psplib_file(data_path("j301_1.sm"));
  EXPECT_EQ(inst.name, "j301_1");
  EXPECT_EQ(inst.horizon, 158);
  ASSERT_EQ(inst.jobs.size(), 32u);
  EXPECT_EQ(inst.capacities, (std::vector<int>{12, 13, 4, 12}));
  EXPECT_EQ(inst.jobs[0].successors, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(inst.jobs[0].duration, 0);
  const auto& j2 = inst.jobs[1];
  EXPECT_EQ(j2.number, 2);
  EXPECT_EQ(j2.duration, 8);
  EXPECT_EQ(j2.requests, (std::vector<int>{4, 0, 0, 0}));
  EXPECT_EQ(j2.successors, (std::vector<int>{6, 11, 15}));
  EXPECT_EQ(j2.line, 56);
  EXPECT_TRUE(inst.jobs[31].successors.empty());
  EXPECT_EQ(inst.jobs[25].requests, (std::vector<int>{0, 0, 4, 0}));  // job 26
}

TEST(PsplibParser, ReadsAnotherInstance) {
  const auto inst = demir::psplib::parse_psplib_file(data_path("j3048_10.sm"));
  EXPECT_EQ(inst.jobs.size(), 32u);
  EXPECT_EQ(inst.horizon, 167);
  EXPECT_EQ(inst.capacities.size(), 4u);
}

TEST(PsplibParser, ToleratesCrlfAndSpacing) {
  const std::string crlf = std::regex_replace(kGood, std::regex("\n"), "\r\n");
  EXPECT_EQ(parse_text(crlf).jobs.size(), 32u);
  EXPECT_EQ(parse_text(edited("  2        1          3           6  11  15", "2 1 3 6 11 15")).jobs[1].successors.size(), 3u);
}

TEST(PsplibParser, RefusesMalformedFilesWithTheLine) {
  auto r = refusal(edited("  2        1          3           6  11  15", "  2        1          3           6  11"));
  EXPECT_EQ(r.line, 20);
  EXPECT_NE(r.message.find("declares 3 successors but lists 2"), std::string::npos) << r.message;

  r = refusal(edited("  2      1     8       4", "  2      1     x       4"));
  EXPECT_EQ(r.line, 56);
  EXPECT_EQ(r.column, 16);
  EXPECT_NE(r.message.find("found 'x'"), std::string::npos) << r.message;

  r = refusal(edited("  2      1     8       4", "  2      1     8       40"));
  EXPECT_EQ(r.line, 56);
  EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;

  r = refusal(edited("  2        1          3", "  2        2          3"));
  EXPECT_EQ(r.line, 20);
  EXPECT_NE(r.message.find("single-mode"), std::string::npos) << r.message;

  r = refusal(edited("  2        1          3           6  11  15", "  2        1          3           6  11  40"));
  EXPECT_NE(r.message.find("not a job"), std::string::npos) << r.message;

  // Job 30 → 2 closes the cycle 2 → 6 → 30 → 2.
  r = refusal(edited(" 30        1          1          32", " 30        1          2          32   2"));
  EXPECT_NE(r.message.find("cycle"), std::string::npos) << r.message;
  EXPECT_GT(r.line, 18);

  r = refusal(edited("  32        1          0", ""));
  EXPECT_NE(r.message.find("expected 32 rows"), std::string::npos) << r.message;

  r = refusal(edited("  3      1     4      10    0    0    0", "  4      1     4      10    0    0    0"));
  EXPECT_EQ(r.line, 57);
  EXPECT_NE(r.message.find("expected job 3"), std::string::npos) << r.message;

  r = refusal(edited("   12   13    4   12", "   12   13    4"));
  EXPECT_NE(r.message.find("expected 4 capacities"), std::string::npos) << r.message;

  r = refusal(edited("  - nonrenewable              :  0", "  - nonrenewable              :  2"));
  EXPECT_EQ(r.line, 10);
  EXPECT_NE(r.message.find("not supported"), std::string::npos) << r.message;

  r = refusal(edited("RESOURCEAVAILABILITIES:", "SOMETHING ELSE:"));
  EXPECT_NE(r.message.find("missing section 'RESOURCEAVAILABILITIES:'"), std::string::npos) << r.message;

  r = refusal(edited("  7      1     5       4", "  7      1     99999999999       4"));
  EXPECT_EQ(r.line, 61);

  r = refusal(edited("  9      1     2       6    0    0    0", "garbage here"));
  EXPECT_EQ(r.line, 63);

  r = refusal("");
  EXPECT_NE(r.message.find("empty"), std::string::npos) << r.message;
  r = refusal(kGood.substr(0, kGood.size() / 2));  // truncated
  EXPECT_FALSE(r.message.empty());
  r = refusal("this is not a PSPLIB file\n");
  EXPECT_NE(r.message.find("PSPLIB"), std::string::npos) << r.message;
  EXPECT_THROW(demir::psplib::parse_psplib_file(data_path("missing.sm")), demir::InputError);
}

TEST(PsplibOptimum, ReadsTheTable) {
  const auto table = demir::psplib::OptimumTable::parse_file(data_path("j30opt.sm"));
  EXPECT_EQ(table.size(), 480u);
  EXPECT_EQ(table.makespan(1, 1), 43);
  EXPECT_EQ(table.makespan("j301_1"), 43);
  EXPECT_EQ(table.makespan("some/dir/j3048_10.sm"), 54);
  EXPECT_EQ(table.makespan("j3011_3.sm"), 81);
  EXPECT_FALSE(table.makespan("j3049_1"));
  EXPECT_FALSE(table.makespan("nonsense"));
}

TEST(PsplibOptimum, InstanceKeys) {
  EXPECT_EQ(demir::psplib::instance_key("j301_1"), std::make_pair(1, 1));
  EXPECT_EQ(demir::psplib::instance_key("j3048_10.sm"), std::make_pair(48, 10));
  EXPECT_EQ(demir::psplib::instance_key("j12012_3.sm"), std::make_pair(12, 3));
  EXPECT_FALSE(demir::psplib::instance_key("j30_x"));
  EXPECT_FALSE(demir::psplib::instance_key("plain"));
}

TEST(PsplibOptimum, RefusesBadTables) {
  std::istringstream empty("header only\n");
  EXPECT_THROW(demir::psplib::OptimumTable::parse(empty, "o.sm"), demir::InputError);
  std::istringstream dup("1 1 43 0.3\n1 1 44 0.1\n");
  try {
    demir::psplib::OptimumTable::parse(dup, "o.sm");
    FAIL();
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().line, 2);
  }
}

}  // namespace
