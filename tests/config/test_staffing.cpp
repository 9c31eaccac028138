// validate_staffing: slots no team could fill are refused with the counts that show why.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>

namespace {

using demir::test::errors_of;
using demir::test::has_error;

std::vector<demir::InputError> config_errors(const std::string& text) {
  return errors_of([&] {
    (void)demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
  });
}

const std::string kTeam =
    "team:\n"                                                        // line 1
    "  - {id: r1, capabilities: [gripper, camera], capacity: 20}\n"  // 2
    "  - {id: r2, capabilities: [gripper], capacity: 5}\n"           // 3
    "  - {id: r3, capabilities: [push]}\n";                          // 4

TEST(Staffing, AcceptsWhatTheTeamCanDo) {
  EXPECT_NO_THROW((void)demir::parse_run_config(demir::Params(
      demir::load_yaml_string(kTeam + "mission:\n  tasks:\n    - {id: a, type: work, reqcap: gripper, reqno: 2}\n"
                                      "    - {id: b, type: work, slots: [{capabilities: camera}, {capabilities: push}]}\n",
                              "c.yaml"),
      "c.yaml")));
}

TEST(Staffing, TooFewRobotsWithTheCapabilities) {
  const auto errors = config_errors(kTeam + "mission:\n  tasks:\n    - {id: lift, type: work, reqcap: [gripper], reqno: 3}\n");
  EXPECT_TRUE(has_error(errors, 7, 56,
                        "task 'lift' needs 3 robots with [gripper], but only 2 robots of the team have them (r1, r2)"));
}

TEST(Staffing, NoRobotHasTheCapabilities) {
  const auto errors = config_errors(kTeam + "mission:\n  tasks:\n    - {id: fly, type: work, reqcap: [wings, camera]}\n");
  EXPECT_TRUE(has_error(errors, 7, 37, "task 'fly' needs 1 robot with [camera, wings], but no robot of the team has them"));
}

TEST(Staffing, CapabilityNobodyHasSuggestsAMisspelling) {
  const auto errors = config_errors(
      "team:\n  - {id: r1, capabilities: [griper]}\n  - {id: r2, capabilities: [camera]}\n"
      "mission:\n  tasks:\n    - {id: grab, type: work, reqcap: [gripper, camera]}\n");
  EXPECT_TRUE(has_error(errors, 6, 38,
                        "task 'grab' needs 1 robot with [camera, gripper], but no robot of the team has them; no robot "
                        "has 'gripper' (did you mean 'griper', which r1 has?)"));
}

TEST(Staffing, OneSlotOfSeveral) {
  const auto errors = config_errors(
      kTeam + "mission:\n  tasks:\n    - id: t\n      type: work\n      slots:\n        - {capabilities: [push], count: 2}\n"
              "        - {capabilities: [camera]}\n");
  EXPECT_TRUE(has_error(errors, 10, 11, "task 't' slot 1 needs 2 robots with [push], but only 1 robot of the team has them (r3)"));
  EXPECT_EQ(errors.size(), 1u) << demir::test::listing(errors);
}

TEST(Staffing, SlotsTogetherNeedDistinctRobots) {
  // Each slot alone is fine (r1 has a camera, r1 and r2 grippers) but three places need three robots.
  const auto errors = config_errors(
      kTeam + "mission:\n  tasks:\n    - id: t\n      type: work\n      slots:\n        - {capabilities: [gripper], count: 2}\n"
              "        - {capabilities: [camera]}\n");
  EXPECT_TRUE(has_error(errors, 7, 7, "task 't' needs 3 robots in its slots together, but only 2 distinct robots of the team can fill them"));
}

TEST(Staffing, CapacityBelowReqcs) {
  const auto errors = config_errors(kTeam + "mission:\n  tasks:\n    - {id: haul, type: work, reqcap: gripper, reqno: 2, reqcs: 10}\n");
  EXPECT_TRUE(has_error(errors, 7, 54,
                        "task 'haul' needs 2 robots with [gripper] and capacity >= 10 (reqcs), but only 1 robot of the 2 "
                        "with them has that capacity (r1)"));
}

TEST(Staffing, TaskTypeCapabilitiesAreAddedToEachSlot) {
  demir::Mission m = demir::parse_mission(
      demir::Params(demir::load_yaml_string("tasks: [{id: a, type: grab, reqcap: camera}]\n", "m.yaml"), "m.yaml"));
  demir::Team team;
  team.robots.push_back({"r1", {"camera"}, 1, 0.1, 0.03, std::nullopt, {}});
  EXPECT_NO_THROW(demir::validate_staffing(m, team));
  const auto errors = errors_of([&] { demir::validate_staffing(m, team, {{"grab", {"gripper"}}}); });
  EXPECT_TRUE(has_error(errors, 1, 37, "task 'a' needs 1 robot with [camera, gripper], but no robot of the team has them"));
}

}  // namespace
