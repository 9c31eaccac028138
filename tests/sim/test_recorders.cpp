// The runner's recorder interface (RunOptions::recorders) and progress callback: a recorder of
// one's own is fed exactly what the output folder's files get.
#include "sim_fixture.hpp"

#include <sstream>

using namespace demir;
using namespace demir::test;

namespace {

// Keeps what it is fed, in the output folder's formats.
class Keeper final : public sim::Recorder {
 public:
  void event(const agent::Event&, std::string_view line) override { events << line << '\n'; }
  void pose(double t, const std::string& robot, const Pose2& p) override {
    char row[160];
    std::snprintf(row, sizeof row, "%.6f,%s,%.6f,%.6f,%.6f\n", t, robot.c_str(), p.position.x(), p.position.y(),
                  p.heading);
    poses << row;
  }
  void finish(const std::string& s) override {
    summary = s;
    ++finished;
  }
  std::ostringstream events, poses;
  std::string summary;
  int finished{0};
};

TEST(Recorders, ARecorderOfOnesOwnGetsWhatTheOutputFolderGets) {
  auto cfg = warmup();
  cfg.failures.clear();
  sim::RunOptions opt;
  opt.deterministic_summary = true;
  opt.failures = {{"r3", 40.0}};  // robot_failed and its consequences are recorded too
  auto keeper = std::make_shared<Keeper>();
  opt.recorders = {keeper};
  const auto dir = out_dir("recorders_keeper");
  opt.out_dir = dir;
  const auto r = sim::run(cfg, opt, sim_loader());
  EXPECT_EQ(keeper->finished, 1);
  EXPECT_EQ(keeper->events.str(), slurp(dir / "events.jsonl"));
  EXPECT_EQ("t,robot,x,y,heading\n" + keeper->poses.str(), slurp(dir / "trajectories.csv"));
  EXPECT_EQ(keeper->summary, slurp(dir / "summary.json"));
  // Every event kept is recorded, in order, and the last is the end.
  std::size_t lines = 0;
  for (const char c : keeper->events.str()) lines += c == '\n';
  EXPECT_EQ(lines, r.events.size());
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().type, "mission_end");
}

TEST(Recorders, WithoutAnOutputFolderOnlyTheGivenRecordersAreFed) {
  sim::RunOptions opt;
  opt.deterministic_summary = true;
  auto keeper = std::make_shared<Keeper>();
  opt.recorders = {keeper};
  const auto r = sim::run(warmup(), opt, sim_loader());
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_NE(keeper->summary.find("\"achieved\": true"), std::string::npos) << keeper->summary;
  EXPECT_NE(keeper->events.str().find("\"type\":\"mission_end\""), std::string::npos);
}

TEST(Recorders, ProgressEndsWithTheLastTickAndNeverGoesBack) {
  sim::RunOptions opt;
  std::vector<sim::RunProgress> seen;
  opt.progress = [&](const sim::RunProgress& p) { seen.push_back(p); };
  const auto r = sim::run(warmup(), opt, sim_loader());
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(seen.back().last);
  EXPECT_DOUBLE_EQ(seen.back().t, r.end_time);
  EXPECT_EQ(seen.back().tasks_achieved, r.tasks_achieved);
  EXPECT_EQ(seen.back().tasks_total, r.tasks_total);
  EXPECT_EQ(seen.back().messages, r.transport.sent);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].t, seen[i - 1].t);
    EXPECT_GE(seen[i].tasks_achieved, seen[i - 1].tasks_achieved);
    EXPECT_FALSE(seen[i - 1].last);
  }
}

}  // namespace
