// Whole runs through demir::sim::run with the real plugins, checked with the invariant checker.
#include "sim_fixture.hpp"

#include <demir/psplib/conversion.hpp>

#include <nlohmann/json.hpp>

using namespace demir;
using namespace demir::test;

namespace {

TEST(EndToEnd, WarmupMissionIsAchievedOnTheKinematicWorld) {
  const auto cfg = warmup();
  const auto r = run_checked(cfg, {}, "warmup_kinematic");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(r.tasks_achieved, cfg.mission.size());
  for (const auto& t : cfg.mission.tasks()) EXPECT_EQ(of_type(r, "task_achieved", t.id).size(), 1u) << t.id;
  // The reqno = 2 tasks ran with coalitions of two grippers.
  for (const char* t : {"clear_path", "assemble"}) {
    const auto started = of_type(r, "task_started", t);
    ASSERT_FALSE(started.empty()) << t;
    EXPECT_EQ(started.back().robots.size(), 2u) << t;
    for (const auto& m : started.back().robots) EXPECT_NE(m, "r3") << "r3 has no gripper";
  }
  EXPECT_GT(r.transport.sent, 0u);
  EXPECT_EQ(r.refused, 0u);
  EXPECT_GT(r.completion_time, 0.0);
}

TEST(EndToEnd, WarmupMissionIsAchievedOnTheAbstractWorld) {
  auto cfg = warmup();
  cfg.world.id = "abstract";
  cfg.world.params = Params();
  const auto r = run_checked(cfg, {}, "warmup_abstract");
  EXPECT_TRUE(r.achieved) << r.reason;
  // Without space there is no travel: the mission takes the critical path of work durations
  // (survey 20 + inspect 15 + photograph 10 + report 5 = 50 s, or clear 30 + assemble 40 + 5 = 75 s).
  EXPECT_NEAR(r.completion_time, 75.0, 0.5);
}

TEST(EndToEnd, SameSeedGivesByteIdenticalOutputs) {
  const auto cfg = warmup();
  sim::RunOptions opt;
  opt.trajectory_period = 0.25;
  run_checked(cfg, opt, "same_seed_a");
  run_checked(cfg, opt, "same_seed_b");
  for (const char* f : {"events.jsonl", "summary.json", "trajectories.csv"}) {
    const auto a = slurp(std::filesystem::path(DEMIR_SIM_WORK_DIR) / "same_seed_a" / f);
    const auto b = slurp(std::filesystem::path(DEMIR_SIM_WORK_DIR) / "same_seed_b" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f << " differs between two runs with the same seed";
  }
}

TEST(EndToEnd, SummaryHasTheDocumentedFields) {
  const auto cfg = warmup();
  sim::RunOptions opt;
  opt.out_dir = out_dir("summary_fields");
  const auto r = run_and_check(cfg, opt, sim_loader(), opt.out_dir);
  const auto s = nlohmann::json::parse(slurp(opt.out_dir / "summary.json"));
  for (const char* k : {"achieved", "tasks_total", "tasks_achieved", "completion_time_s", "total_path_length_m",
                        "messages_sent", "bytes_sent", "seed", "robots", "decision_time_us"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["tasks_achieved"].get<std::size_t>(), r.tasks_achieved);
  EXPECT_EQ(s["messages_sent"].get<std::uint64_t>(), r.transport.sent);
  EXPECT_GT(s["decision_time_us"]["count"].get<std::size_t>(), 0u);
  double path = 0;
  for (const auto& [id, rb] : s["robots"].items()) {
    for (const char* k : {"busy_s", "idle_s", "path_length_m", "tasks"}) EXPECT_TRUE(rb.contains(k)) << id << " " << k;
    path += rb["path_length_m"].get<double>();
  }
  EXPECT_NEAR(path, s["total_path_length_m"].get<double>(), 1e-9);
  // Trajectories: the header, then rows of five fields.
  std::istringstream traj(slurp(opt.out_dir / "trajectories.csv"));
  std::string line;
  std::getline(traj, line);
  EXPECT_EQ(line, "t,robot,x,y,heading");
  ASSERT_TRUE(std::getline(traj, line));
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 4);
}

TEST(EndToEnd, TwoAuctionsForTheSameTaskOnlyTheCheaperContinues) {
  // At t = 0 both camera robots r1 and r3 announce `survey`; r3 is much closer.
  const auto r = run_checked(warmup(), {}, "same_task_auctions");
  const auto opened = of_type(r, "auction_opened", "survey");
  ASSERT_GE(opened.size(), 2u);
  const auto cancelled = of_type(r, "auction_cancelled", "survey");
  ASSERT_EQ(cancelled.size(), 1u);
  EXPECT_EQ(cancelled[0].robots, std::vector<std::string>{"r1"});
  const auto awarded = of_type(r, "awarded", "survey");
  ASSERT_EQ(awarded.size(), 1u);
  EXPECT_EQ(awarded[0].robots, std::vector<std::string>{"r3"});
}

TEST(EndToEnd, UnachievableWhenTheNeededRobotsFail) {
  // Without two grippers, clear_path can never be staffed.
  sim::RunOptions opt;
  opt.failures = {{"r2", 1.0}, {"r4", 1.0}};
  const auto r = run_checked(warmup(), opt, "unachievable");
  EXPECT_FALSE(r.achieved);
  EXPECT_NE(r.reason.find("unachievable"), std::string::npos) << r.reason;
  EXPECT_LT(r.end_time, 2.0);
  EXPECT_EQ(of_type(r, "robot_failed").size(), 2u);
}

TEST(EndToEnd, TimeLimitStopsTheRun) {
  auto cfg = warmup();
  cfg.time_limit = 20.0;
  const auto r = run_checked(cfg, {}, "time_limit");
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason, "time limit");
  EXPECT_NEAR(r.end_time, 20.0, 0.06);
}

TEST(EndToEnd, BadFailureInjectionIsAnInputError) {
  sim::RunOptions opt;
  opt.failures = {{"nobody", 3.0}};
  EXPECT_THROW(sim::run(warmup(), opt, sim_loader()), InputErrors);
}

TEST(EndToEnd, LossyDelayedDuplicatingNetworkStillAchievesTheMission) {
  // 100 ms latency, 10 % loss, 5 % duplicates: auctions need a deadline, lost messages are
  // repaired by retransmission and heartbeats.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto cfg = warmup();
    cfg.seed = seed;
    cfg.agent.auction_deadline = 0.5;
    cfg.transport.params = Params(YAML::Load("{latency: 0.1, loss: 0.1, duplicate: 0.05}"), "test");
    const auto r = run_checked(cfg, {}, "lossy_" + std::to_string(seed), 5.0);
    EXPECT_TRUE(r.achieved) << "seed " << seed << ": " << r.reason;
    EXPECT_GT(r.transport.dropped, 0u) << "seed " << seed;
  }
}

TEST(EndToEnd, PsplibJ30InstanceIsAchieved) {
  const auto instance = psplib::parse_psplib_file(DEMIR_SOURCE_DIR "/tests/psplib/data/j301_1.sm");
  const auto yaml = psplib::run_config_yaml(instance);
  const auto cfg = parse_run_config(Params(load_yaml_string(yaml, "j301_1.yaml"), "j301_1.yaml"));
  const auto r = run_checked(cfg, {}, "psplib_j301_1");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(r.tasks_achieved, 30u);
  // No schedule can beat the instance's optimum makespan (43 periods of 1 s).
  EXPECT_GE(r.completion_time, 43.0 - 1e-9);
}

TEST(EndToEnd, ZmqRadioWithRangeAndLossAchievesTheMissionDeterministically) {
  // Real ZeroMQ sockets (inproc): 4 m range, loss growing with distance, 50 ms latency.
  auto cfg = warmup();
  cfg.transport.id = "zmq_radio";
  cfg.transport.params = Params(YAML::Load("{latency: 0.05, loss: 0.05, range: 4.0, loss_at_range: 0.3}"), "test");
  cfg.agent.auction_deadline = 0.5;
  const auto a = run_checked(cfg, {}, "zmq_a", 5.0);
  const auto b = run_checked(cfg, {}, "zmq_b", 5.0);
  EXPECT_TRUE(a.achieved) << a.reason;
  EXPECT_GT(a.transport.dropped, 0u);
  EXPECT_EQ(slurp(std::filesystem::path(DEMIR_SIM_WORK_DIR) / "zmq_a" / "events.jsonl"),
            slurp(std::filesystem::path(DEMIR_SIM_WORK_DIR) / "zmq_b" / "events.jsonl"));
}

}  // namespace
