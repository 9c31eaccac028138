// Run configs: every field read, the compact team form, and every refusal with line and column.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>

#include <cmath>

namespace {

using demir::test::errors_of;
using demir::test::has_error;

demir::RunConfig config_from(const std::string& text) {
  return demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
}
std::vector<demir::InputError> config_errors(const std::string& text) {
  return errors_of([&] { (void)config_from(text); });
}

// An inline mission, so the line numbers of each test are all in one string.
const std::string kMission = "mission:\n  tasks: [{id: a, type: work}]\n";  // lines 1-2

TEST(RunConfig, ReadsEveryFieldAndResolvesTheMissionPath) {
  const demir::RunConfig c = demir::load_run_config(DEMIR_TEST_DATA "/small_config.yaml");
  EXPECT_EQ(c.source_file, DEMIR_TEST_DATA "/small_config.yaml");
  EXPECT_EQ(c.name, "small-run");
  EXPECT_EQ(c.mission.name, "small");
  EXPECT_EQ(c.mission.source_file, DEMIR_TEST_DATA "/small_mission.yaml");
  ASSERT_EQ(c.mission.size(), 2u);
  ASSERT_EQ(c.team.robots.size(), 2u);
  const auto& r1 = c.team.robots[0];
  EXPECT_EQ(r1.id, "r1");
  EXPECT_EQ(r1.capabilities, (std::vector<std::string>{"camera", "gripper"}));
  EXPECT_TRUE(std::isinf(r1.capacity));
  EXPECT_DOUBLE_EQ(r1.max_speed, 0.075);
  ASSERT_TRUE(r1.start.has_value());
  EXPECT_EQ(r1.start->position, demir::Vec2(0.5, 0.5));
  EXPECT_DOUBLE_EQ(r1.start->heading, 1.0);
  const auto& r2 = c.team.robots[1];
  EXPECT_EQ(r2.capabilities, std::vector<std::string>{"gripper"});
  EXPECT_DOUBLE_EQ(r2.capacity, 50);
  EXPECT_DOUBLE_EQ(r2.max_speed, 0.1);
  EXPECT_DOUBLE_EQ(r2.radius, 0.04);
  EXPECT_FALSE(r2.start.has_value());
  EXPECT_EQ(c.world.id, "kinematic");
  EXPECT_DOUBLE_EQ(c.world.params.number("reach", 1), 0.04);
  EXPECT_EQ(c.world.where.line, 7);
  EXPECT_EQ(c.transport.id, "ideal");
  EXPECT_TRUE(c.transport.params.empty());
  EXPECT_EQ(c.transport.where.line, 8);
  EXPECT_EQ(c.transport.where.column, 12);
  EXPECT_EQ(c.tie_break.id, "gpr");
  EXPECT_DOUBLE_EQ(c.tie_break.params.number("cost_epsilon", 0), 1e-6);
  EXPECT_EQ(c.selection, "greedy");
  EXPECT_EQ(c.selection_params.integer("horizon", 0), 3);
  ASSERT_EQ(c.cost_functions.count("work"), 1u);
  EXPECT_EQ(c.cost_functions.at("work").id, "travel-time");
  ASSERT_EQ(c.task_type_params.count("work"), 1u);
  EXPECT_DOUBLE_EQ(c.task_type_params.at("work").number("tolerance", 0), 0.05);
  EXPECT_DOUBLE_EQ(c.agent.auction_deadline, 0.5);
  EXPECT_DOUBLE_EQ(c.agent.heartbeat_period, 0.5);
  EXPECT_DOUBLE_EQ(c.agent.failure_timeout, 3);
  EXPECT_DOUBLE_EQ(c.agent.switch_margin, 0.1);
  EXPECT_TRUE(c.agent.periodic_statuses);
  EXPECT_TRUE(c.agent.defer_announce);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_DOUBLE_EQ(c.time_step, 0.1);
  EXPECT_DOUBLE_EQ(c.time_limit, 600);
}

TEST(RunConfig, DefaultsWhenOmitted) {
  const auto c = config_from(kMission + "team: [{id: r1}]\n");
  EXPECT_EQ(c.name, "c");
  EXPECT_EQ(c.world.id, "kinematic");
  EXPECT_EQ(c.transport.id, "ideal");
  EXPECT_EQ(c.tie_break.id, "gpr");
  EXPECT_EQ(c.selection, "dptss");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_DOUBLE_EQ(c.time_step, 0.05);
  EXPECT_DOUBLE_EQ(c.time_limit, 3600);
  EXPECT_DOUBLE_EQ(c.agent.failure_timeout, 5.0);
  EXPECT_FALSE(c.agent.periodic_statuses) << "delta statuses by default";
  EXPECT_FALSE(c.agent.defer_announce);
}

TEST(RunConfig, GeneratedTeam) {
  auto c = config_from(kMission + "team: {generate: {count: 12, prefix: bot, capabilities: [push, camera], max_speed: 0.2}}\n");
  ASSERT_EQ(c.team.robots.size(), 12u);
  EXPECT_EQ(c.team.robots[0].id, "bot01");
  EXPECT_EQ(c.team.robots[11].id, "bot12");
  EXPECT_EQ(c.team.robots[5].capabilities, (std::vector<std::string>{"camera", "push"}));
  EXPECT_DOUBLE_EQ(c.team.robots[5].max_speed, 0.2);
  c = config_from(kMission + "team:\n  - {generate: {count: 2, capabilities: push}}\n  - {id: eye, capabilities: camera}\n");
  ASSERT_EQ(c.team.robots.size(), 3u);
  EXPECT_EQ(c.team.robots[0].id, "r1");
  EXPECT_EQ(c.team.robots[2].id, "eye");
}

TEST(RunConfig, InlineMissionErrorsAreInTheConfigFile) {
  const auto errors = config_errors("mission:\n  tasks: [{id: a, type: work, reqno: 0}]\nteam: [{id: r1}]\n");
  EXPECT_TRUE(has_error(errors, 2, 38, "reqno must be at least 1"));
  EXPECT_EQ(errors[0].where().file, "c.yaml");
}

TEST(RunConfig, MissionFileErrorsNameTheMissionFile) {
  auto errors = errors_of([] { (void)demir::load_run_config(DEMIR_TEST_DATA "/missing_mission_config.yaml"); });
  EXPECT_TRUE(has_error(errors, 2, 10, "mission file 'no_such_mission.yaml' not found (looked for "));
  errors = errors_of([] { (void)demir::load_run_config(DEMIR_TEST_DATA "/broken_mission_config.yaml"); });
  ASSERT_EQ(errors.size(), 1u) << demir::test::listing(errors);
  EXPECT_EQ(errors[0].where().file, DEMIR_TEST_DATA "/cycle.yaml");
  EXPECT_NE(errors[0].message().find("dependency cycle"), std::string::npos);
}

TEST(RunConfig, UnknownKeys) {
  auto errors = config_errors(kMission + "team: [{id: r1}]\ntime_limt: 10\n");
  EXPECT_TRUE(has_error(errors, 4, 1, "unknown key 'time_limt'; did you mean 'time_limit'?"));
  errors = config_errors(kMission + "team: [{id: r1, capabilites: [push]}]\n");
  EXPECT_TRUE(has_error(errors, 3, 17, "unknown key 'capabilites'; did you mean 'capabilities'?"));
  errors = config_errors(kMission + "team: [{id: r1}]\nworld: {id: kinematic, param: {}}\n");
  EXPECT_TRUE(has_error(errors, 4, 24, "unknown key 'param'; did you mean 'params'?"));
  errors = config_errors(kMission + "team: [{id: r1}]\nagent: {heartbeat_perod: 1}\n");
  EXPECT_TRUE(has_error(errors, 4, 9, "unknown key 'heartbeat_perod'; did you mean 'heartbeat_period'?"));
  // Every key an agent reads is read by the loader, so a key nobody reads is refused too.
  errors = config_errors(kMission + "team: [{id: r1}]\nagent: {gossip: 2}\n");
  EXPECT_TRUE(has_error(errors, 4, 9, "unknown key 'gossip'; expected one of:"));
}

TEST(RunConfig, AgentTrafficRulesAreCheckedByTheLoader) {
  auto errors = config_errors(kMission + "team: [{id: r1}]\nagent: {statuses: bogus}\n");
  EXPECT_TRUE(has_error(errors, 4, 19, "'statuses': expected 'delta' or 'periodic', found 'bogus'"));
  errors = config_errors(kMission + "team: [{id: r1}]\nagent: {defer_announce: often}\n");
  EXPECT_TRUE(has_error(errors, 4, 25, "'defer_announce': expected true or false, found 'often'"));
}

TEST(RunConfig, WrongTypes) {
  auto errors = config_errors(kMission + "team: [{id: r1, max_speed: fast}]\n");
  EXPECT_TRUE(has_error(errors, 3, 28, "'max_speed': expected a number (m/s), found 'fast'"));
  errors = config_errors(kMission + "team: [{id: r1}]\nseed: -3\n");
  EXPECT_TRUE(has_error(errors, 4, 7, "'seed': expected a non-negative integer, found '-3'"));
  errors = config_errors(kMission + "team: [{id: r1}]\nworld: [kinematic]\n");
  EXPECT_TRUE(has_error(errors, 4, 8, "'world': expected a plugin id or {id, params}, found a list"));
  errors = config_errors(kMission + "team: robots\n");
  EXPECT_TRUE(has_error(errors, 3, 7, "'team': expected a list of robots or {generate: {...}}, found a scalar"));
  errors = config_errors(kMission + "team: [{id: r1}]\ntask_types: {work: 3}\n");
  EXPECT_TRUE(has_error(errors, 4, 20, "'task_types.work': expected a mapping of parameters, found a scalar"));
}

TEST(RunConfig, MissingRequiredFields) {
  auto errors = config_errors("team: [{id: r1}]\n");
  EXPECT_TRUE(has_error(errors, 1, 1, "missing required field 'mission'"));
  errors = config_errors(kMission);
  EXPECT_TRUE(has_error(errors, 1, 1, "missing required field 'team'"));
  errors = config_errors(kMission + "team: [{capabilities: [push]}]\n");
  EXPECT_TRUE(has_error(errors, 3, 8, "missing required field 'id'"));
  errors = config_errors(kMission + "team: [{id: r1}]\nworld: {params: {}}\n");
  EXPECT_TRUE(has_error(errors, 4, 8, "missing required field 'id'"));
  errors = config_errors(kMission + "team: []\n");
  EXPECT_TRUE(has_error(errors, 3, 7, "'team': expected at least one robot"));
  errors = config_errors(kMission + "team: [{id: r1}]\ncost_functions: {work: }\n");
  EXPECT_TRUE(has_error(errors, 4, 24, "'cost_functions.work': expected a plugin id or {id, params}"));
  errors = config_errors(kMission + "team: {generate: {prefix: r}}\n");
  EXPECT_TRUE(has_error(errors, 3, 18, "missing required field 'count'"));
}

TEST(RunConfig, UnknownSelection) {
  const auto errors = config_errors(kMission + "team: [{id: r1}]\nselection: dptts\n");
  EXPECT_TRUE(has_error(errors, 4, 12, "unknown selection 'dptts'; did you mean 'dptss'?"));
}

TEST(RunConfig, DuplicateRobotIds) {
  const auto errors = config_errors(kMission + "team:\n  - {id: r1}\n  - {id: r1}\n");
  EXPECT_TRUE(has_error(errors, 5, 5, "duplicate robot id 'r1' (first declared at c.yaml:4:5)"));
}

TEST(RunConfig, NegativeOrNonFiniteQuantities) {
  auto errors = config_errors(kMission + "team: [{id: r1, radius: -0.1}]\n");
  EXPECT_TRUE(has_error(errors, 3, 25, "'radius': expected a positive number (m), found -0.1"));
  errors = config_errors(kMission + "team: [{id: r1, capacity: .inf}]\n");
  EXPECT_TRUE(has_error(errors, 3, 27, "'capacity': expected a finite number"));
  errors = config_errors(kMission + "team: [{id: r1}]\ntime_step: 0\n");
  EXPECT_TRUE(has_error(errors, 4, 12, "'time_step': expected a positive number (s)"));
  errors = config_errors(kMission + "team: [{id: r1}]\ntime_limit: .nan\n");
  EXPECT_TRUE(has_error(errors, 4, 13, "'time_limit': expected a finite number (s)"));
  errors = config_errors(kMission + "team: [{id: r1}]\nagent: {heartbeat_period: 2, failure_timeout: 1}\n");
  EXPECT_TRUE(has_error(errors, 4, 47, "'failure_timeout' must exceed 'heartbeat_period'"));
}

TEST(RunConfig, RobotStartOutsideTheArena) {
  const auto errors = config_errors(kMission + "team: [{id: r1, start: {position: [6, 1]}}]\n");
  EXPECT_TRUE(has_error(errors, 3, 8, "robot 'r1' starts at [6, 1], outside the arena (from [0, 0] to [5, 5] m)"));
}

TEST(RunConfig, CostFunctionForATypeTheMissionLacks) {
  const auto errors = config_errors(kMission + "team: [{id: r1}]\ncost_functions: {wrok: travel-time}\n");
  EXPECT_TRUE(has_error(errors, 4, 18, "'cost_functions': no task of the mission has type 'wrok'; did you mean 'work'?"));
}

TEST(RunConfig, CollectsEveryErrorOfTheFile) {
  const auto errors = config_errors(kMission +
                                    "team:\n"
                                    "  - {id: r1, max_speed: -1}\n"
                                    "  - {id: r2, radius: x}\n"
                                    "selection: nope\n"
                                    "seed: x\n");
  EXPECT_TRUE(has_error(errors, 4, 25, "'max_speed'"));
  EXPECT_TRUE(has_error(errors, 5, 22, "'radius'"));
  EXPECT_TRUE(has_error(errors, 6, 12, "unknown selection 'nope'"));
  EXPECT_TRUE(has_error(errors, 7, 7, "'seed'"));
  EXPECT_EQ(errors.size(), 4u) << demir::test::listing(errors);
}

}  // namespace
