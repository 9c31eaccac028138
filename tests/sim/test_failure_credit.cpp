// A failed robot is never credited and a coalition never finishes short of its slots (issue 14,
// item 4): the leader reports a task achieved only once every member said its share is done.
#include "sim_fixture.hpp"

#include <demir/psplib/conversion.hpp>
#include <demir/psplib/instance.hpp>

#include <gtest/gtest.h>

namespace demir::test {
namespace {

RunConfig j301_1() {
  const auto inst = psplib::parse_psplib_file(DEMIR_SOURCE_DIR "/tests/psplib/data/j301_1.sm");
  return parse_run_config(Params(load_yaml_string(psplib::run_config_yaml(inst), "j301_1.yaml"), "j301_1.yaml"));
}

// Issue 14: r1_7 fails 10.39 s in, working on a job; the job was achieved in its name, a unit short.
TEST(FailureCredit, AJobWhoseMemberFailsIsRestaffedNotCreditedToIt) {
  auto cfg = j301_1();
  cfg.seed = 1943785943;
  sim::RunOptions opt;
  opt.failures = {{"r1_7", 10.39}};
  const auto r = run_checked(cfg, opt, "failure_credit_j301_1");
  EXPECT_TRUE(r.achieved) << r.reason;
  bool was_in_a_job = false;
  for (const auto& e : r.events) {
    if (e.type == "task_started" && e.t <= 10.39 && has(e.robots, "r1_7")) was_in_a_job = true;
    if (e.type == "task_achieved" && e.t > 10.39) {
      EXPECT_FALSE(has(e.robots, "r1_7")) << e.task << " at " << e.t;
    }
  }
  EXPECT_TRUE(was_in_a_job) << "the failure no longer hits a job in execution: the test lost its point";
}

}  // namespace
}  // namespace demir::test
