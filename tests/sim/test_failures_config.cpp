// The run config's `failures:` section: read and validated with FILE:LINE:COL, and merged with
// `demir run --fail` (flags add to the config's list).
#include "config/expect_errors.hpp"
#include "sim_fixture.hpp"

#include <cstdlib>
#include <sys/wait.h>

using namespace demir;
using namespace demir::test;

namespace {

const std::string kTeam = R"(mission:
  tasks: [{id: a, type: work}]
team:
  - {id: r1}
  - {id: r2}
)";  // lines 1-5

std::vector<InputError> errors_in(const std::string& failures) {
  return errors_of([&] { (void)parse_run_config(Params(load_yaml_string(kTeam + failures, "c.yaml"), "c.yaml")); });
}

TEST(FailuresConfig, ReadsRobotAndTimeInFileOrder) {
  const auto c = parse_run_config(Params(load_yaml_string(kTeam + "failures: [{robot: r2, at: 30}, {robot: r1, at: 2.5}]\n", "c.yaml"), "c.yaml"));
  ASSERT_EQ(c.failures.size(), 2u);
  EXPECT_EQ(c.failures[0].robot, "r2");
  EXPECT_DOUBLE_EQ(c.failures[0].at, 30.0);
  EXPECT_EQ(c.failures[1].robot, "r1");
  EXPECT_DOUBLE_EQ(c.failures[1].at, 2.5);
  EXPECT_EQ(c.failures[0].where.line, 6);
  EXPECT_TRUE(parse_run_config(Params(load_yaml_string(kTeam, "c.yaml"), "c.yaml")).failures.empty());
}

TEST(FailuresConfig, RefusesUnknownRobotsWithTheNearestId) {
  const auto e = errors_in("failures:\n  - {robot: r3, at: 30}\n  - {robot: rr1, at: 3}\n");
  EXPECT_TRUE(has_error(e, 7, 13, "unknown robot 'r3'")) << listing(e);
  EXPECT_TRUE(has_error(e, 8, 13, "did you mean 'r1'?")) << listing(e);
}

TEST(FailuresConfig, RefusesBadTimes) {
  const auto e = errors_in("failures:\n  - {robot: r1, at: -1}\n  - {robot: r2, at: .inf}\n  - {robot: r2, at: 30 s}\n  - {robot: r2}\n");
  EXPECT_TRUE(has_error(e, 7, 21, "non-negative")) << listing(e);
  EXPECT_TRUE(has_error(e, 8, 21, "finite")) << listing(e);
  EXPECT_TRUE(has_error(e, 9, 21, "expected a number")) << listing(e);
  EXPECT_TRUE(has_error(e, 10, 5, "missing required field 'at'")) << listing(e);
}

TEST(FailuresConfig, RefusesWrongShapesAndUnknownKeys) {
  EXPECT_TRUE(has_error(errors_in("failures: {robot: r1, at: 3}\n"), 6, 11, "expected a list of {robot, at}"));
  EXPECT_TRUE(has_error(errors_in("failures: [r1]\n"), 6, 12, "expected a mapping {robot, at}"));
  const auto e = errors_in("failures: [{robot: r1, at: 3, when: 4}]\n");
  ASSERT_EQ(e.size(), 1u) << listing(e);
  EXPECT_EQ(e[0].where().line, 6);
}

int demir_run(const std::string& args) {
  const std::string cmd = std::string(DEMIR_CLI) + " run " + args + " --quiet --deterministic-summary > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The shipped example: the same events with the failure in the config as with --fail.
TEST(FailuresConfig, SectionGivesTheSameRunAsTheFlag) {
  const auto with_section = out_dir("failures_section"), with_flag = out_dir("failures_flag");
  ASSERT_EQ(demir_run(DEMIR_SOURCE_DIR "/configs/warmup_failure.yaml --out " + with_section.string()), 0);
  ASSERT_EQ(demir_run(DEMIR_SOURCE_DIR "/configs/warmup.yaml --fail r2@60 --out " + with_flag.string()), 0);
  const auto events = slurp(with_section / "events.jsonl");
  EXPECT_NE(events.find(R"("type":"robot_failed","robots":["r2"])"), std::string::npos) << "the section injected no failure";
  EXPECT_EQ(events, slurp(with_flag / "events.jsonl"));
  EXPECT_EQ(slurp(with_section / "trajectories.csv"), slurp(with_flag / "trajectories.csv"));
  const auto cfg = load_run_config(DEMIR_SOURCE_DIR "/configs/warmup_failure.yaml");
  expect_invariants(with_section / "events.jsonl", cfg, invariant_options(cfg, 0.0));  // the radio delivers at once
}

// --fail adds to the section: a second gripper lost makes the mission unachievable (exit 3).
TEST(FailuresConfig, FlagsAddToTheSection) {
  const auto out = out_dir("failures_both");
  EXPECT_EQ(demir_run(DEMIR_SOURCE_DIR "/configs/warmup_failure.yaml --fail r4@1 --out " + out.string()), 3);
  const auto events = slurp(out / "events.jsonl");
  EXPECT_NE(events.find(R"("type":"robot_failed","robots":["r2"])"), std::string::npos) << events.substr(0, 2000);
  EXPECT_NE(events.find(R"("type":"robot_failed","robots":["r4"])"), std::string::npos);
}

}  // namespace
