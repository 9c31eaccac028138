// Mission files: every field read, every refusal with its line and column.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>

namespace {

using demir::test::errors_of;
using demir::test::has_error;

demir::Mission mission_from(const std::string& text) {
  return demir::parse_mission(demir::Params(demir::load_yaml_string(text, "m.yaml"), "m.yaml"));
}
std::vector<demir::InputError> mission_errors(const std::string& text) {
  return errors_of([&] { (void)mission_from(text); });
}

const char* kGood = R"(mission:
  name: demo
  description: two robots lift a box
arena:
  size: [4, 3]
  walls: false
  obstacles:
    - {center: [2, 1.5], size: [0.5, 0.2], heading: 0.5}
objects:
  - id: box1
    kind: box
    pose: {position: [1, 1], heading: -1.57}
    size: [0.2, 0.3]
    mass: 0.8
    friction: 0.3
    restitution: 0.1
  - id: can
zones:
  - {id: goal, center: [3.5, 2.5], size: [0.4, 0.4]}
tasks:
  - id: lift
    type: work
    reqcap: [gripper, camera, gripper]
    reqno: 2
    relinfo: {duration: 10, location: [1, 1]}
    reqcs: 5
  - id: report
    type: work
    deps: lift
    slots:
      - {capabilities: [push], count: 2}
      - {capabilities: camera}
  - id: rest
    type: work
)";

TEST(MissionFile, ReadsEveryField) {
  const demir::Mission m = mission_from(kGood);
  EXPECT_EQ(m.name, "demo");
  EXPECT_EQ(m.description, "two robots lift a box");
  EXPECT_EQ(m.source_file, "m.yaml");
  EXPECT_EQ(m.scenario.arena, demir::Vec2(4, 3));
  EXPECT_FALSE(m.scenario.walls);
  ASSERT_EQ(m.scenario.obstacles.size(), 1u);
  EXPECT_EQ(m.scenario.obstacles[0].size, demir::Vec2(0.5, 0.2));
  EXPECT_DOUBLE_EQ(m.scenario.obstacles[0].heading, 0.5);
  ASSERT_EQ(m.scenario.objects.size(), 2u);
  const auto* box = m.scenario.object("box1");
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->kind, "box");
  ASSERT_TRUE(box->pose.has_value());
  EXPECT_EQ(box->pose->position, demir::Vec2(1, 1));
  EXPECT_DOUBLE_EQ(box->pose->heading, -1.57);
  EXPECT_EQ(box->size, demir::Vec2(0.2, 0.3));
  EXPECT_DOUBLE_EQ(box->mass, 0.8);
  EXPECT_DOUBLE_EQ(box->friction, 0.3);
  EXPECT_DOUBLE_EQ(box->extra.number("restitution", 0.0), 0.1) << "other keys stay readable by the world model";
  EXPECT_EQ(box->where.line, 10);
  const auto* can = m.scenario.object("can");
  ASSERT_NE(can, nullptr);
  EXPECT_EQ(can->kind, "item");
  EXPECT_FALSE(can->pose.has_value());
  ASSERT_NE(m.scenario.zone("goal"), nullptr);
  EXPECT_TRUE(m.scenario.zone("goal")->contains({3.6, 2.6}));

  ASSERT_EQ(m.size(), 3u);
  const demir::Task& lift = m.tasks()[0];
  EXPECT_EQ(lift.id, "lift");
  EXPECT_EQ(lift.type, "work");
  EXPECT_EQ(lift.type_where.line, 22);
  ASSERT_EQ(lift.slots.size(), 1u);
  EXPECT_EQ(lift.slots[0].capabilities, (std::vector<std::string>{"camera", "gripper"})) << "sorted, unique";
  EXPECT_EQ(lift.reqno(), 2);
  EXPECT_DOUBLE_EQ(lift.relinfo.number("duration", 0), 10);
  EXPECT_DOUBLE_EQ(lift.reqcs, 5);
  EXPECT_EQ(lift.where.line, 21);
  EXPECT_EQ(lift.where.column, 5);
  const demir::Task& report = m.tasks()[1];
  EXPECT_EQ(report.deps, std::vector<std::string>{"lift"});
  ASSERT_EQ(report.slots.size(), 2u);
  EXPECT_EQ(report.slots[0].count, 2);
  EXPECT_EQ(report.slots[1].capabilities, std::vector<std::string>{"camera"});
  EXPECT_EQ(report.reqno(), 3);
  const demir::Task& rest = m.tasks()[2];
  ASSERT_EQ(rest.slots.size(), 1u) << "no reqcap/reqno: one robot of any kind";
  EXPECT_TRUE(rest.slots[0].capabilities.empty());
  EXPECT_EQ(rest.reqno(), 1);
  EXPECT_EQ(m.topological_order(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.predecessors()[1], std::vector<int>{0});
}

TEST(MissionFile, NameDefaultsToTheFileStem) {
  const auto m = demir::parse_mission(
      demir::Params(demir::load_yaml_string("tasks: [{id: a, type: work}]\n", "dir/quick.yaml"), "dir/quick.yaml"));
  EXPECT_EQ(m.name, "quick");
  EXPECT_EQ(m.scenario.arena, demir::Vec2(5, 5));
}

TEST(MissionFile, UnknownKeySuggestsTheNearest) {
  auto errors = mission_errors("tasks:\n  - id: a\n    type: work\n    reqnoo: 2\n");
  EXPECT_TRUE(has_error(errors, 4, 5, "unknown key 'reqnoo'; did you mean 'reqno'?"));
  errors = mission_errors("arena: {sise: [1, 1]}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 1, 9, "unknown key 'sise'; did you mean 'size'?"));
  errors = mission_errors("taks: []\n");
  EXPECT_TRUE(has_error(errors, 1, 1, "unknown key 'taks'; did you mean 'tasks'?"));
}

TEST(MissionFile, ObjectKeysThatLookLikeTyposAreRefused) {
  const auto errors = mission_errors("objects:\n  - {id: b, frction: 0.2, restitution: 0.5}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 2, 13, "unknown key 'frction'; did you mean 'friction'?"));
  EXPECT_EQ(errors.size(), 1u) << "restitution is left for the world model" << demir::test::listing(errors);
}

TEST(MissionFile, WrongTypes) {
  auto errors = mission_errors("tasks:\n  - id: a\n    type: work\n    reqno: two\n");
  EXPECT_TRUE(has_error(errors, 4, 12, "'reqno': expected an integer, found 'two'"));
  errors = mission_errors("tasks:\n  - id: a\n    type: [work]\n");
  EXPECT_TRUE(has_error(errors, 3, 11, "'type': expected a string, found a list"));
  errors = mission_errors("tasks: {id: a}\n");
  EXPECT_TRUE(has_error(errors, 1, 8, "'tasks': expected a list, found a mapping"));
  errors = mission_errors("arena: {walls: maybe}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 1, 16, "'walls': expected true or false, found 'maybe'"));
  errors = mission_errors("tasks:\n  - id: a\n    type: work\n    relinfo: [1, 2]\n");
  EXPECT_TRUE(has_error(errors, 4, 14, "'relinfo': expected a mapping, found a list"));
  errors = mission_errors("objects:\n  - id: b\n    pose: {position: [1]}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 3, 22, "'position': expected [x, y] in metres"));
}

TEST(MissionFile, MissingRequiredFields) {
  auto errors = mission_errors("tasks:\n  - type: work\n");
  EXPECT_TRUE(has_error(errors, 2, 5, "missing required field 'id'"));
  errors = mission_errors("tasks:\n  - id: a\n");
  EXPECT_TRUE(has_error(errors, 2, 5, "missing required field 'type'"));
  errors = mission_errors("zones:\n  - {id: z}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 2, 5, "missing required field 'center'"));
  errors = mission_errors("mission: {name: x}\n");
  EXPECT_TRUE(has_error(errors, 1, 1, "a mission needs at least one task under 'tasks'"));
}

TEST(MissionFile, ReqnoBelowOne) {
  auto errors = mission_errors("tasks:\n  - id: a\n    type: work\n    reqno: 0\n");
  EXPECT_TRUE(has_error(errors, 4, 12, "reqno must be at least 1, found 0"));
  errors = mission_errors("tasks:\n  - id: a\n    type: work\n    slots: [{capabilities: [push], count: -1}]\n");
  EXPECT_TRUE(has_error(errors, 4, 43, "slot count must be at least 1, found -1"));
}

TEST(MissionFile, BothSlotFormsInOneTaskAreRefused) {
  const auto errors =
      mission_errors("tasks:\n  - id: a\n    type: work\n    reqno: 2\n    slots: [{capabilities: [push]}]\n");
  EXPECT_TRUE(has_error(errors, 5, 12, "write either 'reqcap' + 'reqno' (one slot) or 'slots' (several), not both"));
}

TEST(MissionFile, DuplicateTaskId) {
  const auto errors = mission_errors("tasks:\n  - {id: a, type: work}\n  - {id: b, type: work}\n  - {id: a, type: work}\n");
  EXPECT_TRUE(has_error(errors, 4, 5, "duplicate task id 'a' (first declared at m.yaml:2:5)"));
}

TEST(MissionFile, DuplicateObjectAndZoneIds) {
  const auto errors = mission_errors(
      "objects: [{id: o}, {id: o}]\nzones: [{id: z, center: [1, 1]}, {id: z, center: [2, 2]}]\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 1, 25, "duplicate object id 'o' (first declared at m.yaml:1:16)"));
  EXPECT_TRUE(has_error(errors, 2, 39, "duplicate zone id 'z'"));
}

TEST(MissionFile, UnknownDependency) {
  const auto errors = mission_errors("tasks:\n  - {id: lift, type: work}\n  - {id: b, type: work, deps: [lfit]}\n");
  EXPECT_TRUE(has_error(errors, 3, 5, "task 'b' depends on unknown task 'lfit'; did you mean 'lift'?"));
}

TEST(MissionFile, CycleIsPrinted) {
  const auto errors = mission_errors(
      "tasks:\n  - {id: a, type: work, deps: [c]}\n  - {id: b, type: work, deps: [a]}\n  - {id: c, type: work, deps: [b]}\n"
      "  - {id: d, type: work}\n");
  ASSERT_EQ(errors.size(), 1u) << demir::test::listing(errors);
  // Printed in dependency order (b before c: c depends on b), from the task it is reported at.
  EXPECT_TRUE(has_error(errors, 3, 5, "dependency cycle: b -> c -> a -> b"));
}

TEST(MissionFile, NegativeOrNonFiniteQuantities) {
  auto errors = mission_errors("objects:\n  - {id: o, mass: -1}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 2, 19, "'mass': expected a positive number (kg), found -1"));
  errors = mission_errors("objects:\n  - {id: o, mass: 0}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 2, 19, "'mass': expected a positive number (kg)"));
  errors = mission_errors("tasks:\n  - {id: a, type: work, reqcs: .nan}\n");
  EXPECT_TRUE(has_error(errors, 2, 32, "'reqcs': expected a finite number"));
  errors = mission_errors("arena: {size: [5, -5]}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 1, 15, "'size': expected two positive extents"));
  errors = mission_errors("objects:\n  - {id: o, size: [.inf, 1]}\ntasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 2, 20, "'size': expected a finite number (m)"));
}

TEST(MissionFile, PositionsOutsideTheArena) {
  const auto errors = mission_errors(
      "arena: {size: [2, 2]}\nobjects:\n  - {id: o, pose: {position: [3, 1]}}\nzones:\n  - {id: z, center: [-1, 1]}\n"
      "tasks: [{id: a, type: work}]\n");
  EXPECT_TRUE(has_error(errors, 3, 30, "object 'o' at [3, 1] is outside the arena (from [0, 0] to [2, 2] m)"));
  EXPECT_TRUE(has_error(errors, 5, 21, "zone 'z' at [-1, 1] is outside the arena"));
}

TEST(MissionFile, BadIds) {
  auto errors = mission_errors("tasks:\n  - {id: 'two words', type: work}\n");
  EXPECT_TRUE(has_error(errors, 2, 10, "task id 'two words' must not contain spaces"));
  errors = mission_errors("tasks:\n  - {id: '', type: work}\n");
  EXPECT_TRUE(has_error(errors, 2, 10, "task id must not be empty"));
}

TEST(MissionFile, CollectsEveryErrorOfTheFile) {
  const auto errors = mission_errors(
      "arena: {size: [5, 5], wals: true}\n"
      "tasks:\n"
      "  - {id: a, type: work, reqno: 0}\n"
      "  - {id: b, type: work, deps: [zz]}\n"
      "  - {id: c, reqno: x}\n");
  EXPECT_TRUE(has_error(errors, 1, 23, "unknown key 'wals'"));
  EXPECT_TRUE(has_error(errors, 3, 32, "reqno must be at least 1"));
  EXPECT_TRUE(has_error(errors, 4, 5, "depends on unknown task 'zz'"));
  EXPECT_TRUE(has_error(errors, 5, 5, "missing required field 'type'"));
  EXPECT_TRUE(has_error(errors, 5, 20, "'reqno': expected an integer"));
  EXPECT_EQ(errors.size(), 5u) << demir::test::listing(errors);
}

TEST(MissionFile, MessagesReadFileLineColumn) {
  const auto errors = mission_errors("tasks:\n  - id: a\n    type: work\n    reqno: 0\n");
  ASSERT_FALSE(errors.empty());
  EXPECT_STREQ(errors[0].what(), "m.yaml:4:12: reqno must be at least 1, found 0");
}

TEST(MissionFile, LoadMissionReadsAFile) {
  const auto errors = errors_of([] { (void)demir::load_mission(DEMIR_TEST_DATA "/cycle.yaml"); });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].where().file, DEMIR_TEST_DATA "/cycle.yaml");
  EXPECT_NE(errors[0].message().find("dependency cycle: "), std::string::npos);
}

TEST(InputKind, DetectsConfigsAndMissions) {
  using demir::InputKind;
  EXPECT_EQ(demir::detect_input_kind(YAML::Load("team: []")), InputKind::run_config);
  EXPECT_EQ(demir::detect_input_kind(YAML::Load("mission: m.yaml")), InputKind::run_config);
  EXPECT_EQ(demir::detect_input_kind(YAML::Load("mission: {name: x}\ntasks: []")), InputKind::mission);
  EXPECT_EQ(demir::detect_input_kind(YAML::Load("tasks: []")), InputKind::mission);
}

}  // namespace
