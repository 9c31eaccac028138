// Issue 4 (liveness): on PSPLIB j305_10 the auction of j22 at t = 48.1 s is cancelled after its
// members lost the tie-break to j17. The task must be announced again and the mission achieved.
#include "sim_fixture.hpp"

#include <demir/psplib/conversion.hpp>

using namespace demir;
using namespace demir::test;

namespace {

TEST(CancelledAuction, TaskIsAnnouncedAgainAfterItsAwardIsDeclined) {
  const auto instance = psplib::parse_psplib_file(DEMIR_SOURCE_DIR "/tests/sim/data/j305_10.sm");
  auto cfg = parse_run_config(Params(load_yaml_string(psplib::run_config_yaml(instance), "j305_10.yaml"), "j305_10.yaml"));
  // Achieved near t = 100 s; a regression would otherwise idle until the converted limit.
  cfg.time_limit = 400;
  const auto r = run_checked(cfg, {}, "cancelled_auction_j305_10");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(r.tasks_achieved, cfg.mission.size());

  // The scenario of the issue: j22's award declined and its auction cancelled. Since Cancels void
  // the coalition in every belief (issue 4, docs/allocation.md), this instance no longer declines
  // j22 (the run's order changed); the mechanism itself is pinned by
  // Negotiator.CancelInTheSameRoundVoidsTheAward. When it does happen, j22 must be auctioned again.
  double cancelled_at = -1;
  for (const auto& e : of_type(r, "auction_cancelled", "j22"))
    if (e.reason.starts_with("could not fill slots") && e.reason.find("lost the tie-break") != std::string::npos)
      cancelled_at = e.t;
  const auto done = of_type(r, "task_achieved", "j22");
  ASSERT_EQ(done.size(), 1u);
  if (cancelled_at < 0) return;
  bool reopened = false;
  for (const auto& e : of_type(r, "auction_opened", "j22")) reopened = reopened || e.t > cancelled_at;
  EXPECT_TRUE(reopened);
  EXPECT_GT(done.front().t, cancelled_at);
}

}  // namespace
