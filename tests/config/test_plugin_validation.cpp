// validate_plugins against the test-only plugins of this folder ("probe" task type, "probe-cost"
// cost function), with a loader that sees only them, so results do not depend on which of the
// real plugins are built.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

namespace {

using demir::MissingPlugin;
using demir::test::errors_of;
using demir::test::has_error;

demir::RunConfig config_from(const std::string& text) {
  return demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
}

struct PluginValidation : ::testing::Test {
  demir::PluginLoader loader{{DEMIR_TEST_PLUGIN_DIR}};
};

const std::string kBase =
    "mission:\n"                                                             // 1
    "  zones: [{id: dock, center: [1, 1]}]\n"                                // 2
    "  tasks:\n"                                                             // 3
    "    - {id: a, type: probe, relinfo: {duration: 3, zone: dock}}\n"       // 4
    "    - {id: b, type: probe, deps: [a], relinfo: {duration: 1}}\n"        // 5
    "team: [{id: r1, capabilities: [camera]}, {id: r2}]\n"                   // 6
    "world: kinematic\n"                                                     // 7
    "transport: {id: ideal}\n"                                               // 8
    "tie_break: gpr\n";                                                      // 9

TEST_F(PluginValidation, LoaderSeesTheTestPlugins) {
  EXPECT_NO_THROW((void)loader.find(demir::plugin::Kind::task_type, "probe"));
  EXPECT_NO_THROW((void)loader.find(demir::plugin::Kind::cost_function, "probe-cost"));
}

TEST_F(PluginValidation, GoodConfigOnlySkipsAbsentPlugins) {
  const auto config = config_from(kBase);
  const auto skipped = demir::validate_plugins(config, loader, MissingPlugin::skip);
  EXPECT_EQ(skipped, (std::vector<std::string>{"world_model 'kinematic'", "transport 'ideal'", "tie_break_rule 'gpr'"}));
}

TEST_F(PluginValidation, MissingPluginsAreReportedWhereNamed) {
  const auto config = config_from(kBase);
  const auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader); });
  EXPECT_TRUE(has_error(errors, 7, 8, "no world_model plugin with id 'kinematic'"));
  EXPECT_TRUE(has_error(errors, 8, 17, "no transport plugin with id 'ideal'"));
  EXPECT_TRUE(has_error(errors, 9, 12, "no tie_break_rule plugin with id 'gpr'"));
  EXPECT_TRUE(has_error(errors, 9, 12, "searched:")) << "the loader's explanation is kept";
  EXPECT_EQ(errors.size(), 3u) << demir::test::listing(errors);
}

TEST_F(PluginValidation, KindMismatchIsExplained) {
  const auto config = config_from(kBase + "cost_functions: {probe: probe}\n");
  const auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader, MissingPlugin::error); });
  EXPECT_TRUE(has_error(errors, 10, 25, "'probe' is a task_type plugin"));
}

TEST_F(PluginValidation, UnknownTaskTypeSuggestsTheNearest) {
  const auto mission = demir::parse_mission(demir::Params(
      demir::load_yaml_string("tasks:\n  - {id: a, type: prbe}\n  - {id: b, type: prbe}\n", "m.yaml"), "m.yaml"));
  const auto errors = errors_of([&] { (void)demir::validate_plugins(mission, loader); });
  EXPECT_TRUE(has_error(errors, 2, 19, "no task_type plugin with id 'prbe'; did you mean 'probe'?"));
  EXPECT_EQ(errors.size(), 1u) << "reported once, where first named" << demir::test::listing(errors);
}

TEST_F(PluginValidation, TaskTypeValidatesEveryTask) {
  const auto mission = demir::parse_mission(demir::Params(
      demir::load_yaml_string("zones: [{id: dock, center: [1, 1]}]\n"
                              "tasks:\n"
                              "  - {id: a, type: probe, relinfo: {duration: 2, zone: dokc}}\n"
                              "  - {id: b, type: probe}\n"
                              "  - {id: c, type: probe, relinfo: {duration: -1}}\n"
                              "  - {id: d, type: probe, relinfo: {duration: 1, extra: 1}}\n"
                              "  - {id: e, type: probe, relinfo: {duration: 1, zone: dock}}\n",
                              "m.yaml"),
      "m.yaml"));
  const auto errors = errors_of([&] { (void)demir::validate_plugins(mission, loader); });
  EXPECT_TRUE(has_error(errors, 3, 55, "unknown zone 'dokc'"));
  EXPECT_TRUE(has_error(errors, 4, 5, "missing required field 'duration'"));
  EXPECT_TRUE(has_error(errors, 5, 46, "'duration': expected a non-negative number (s), found -1"));
  EXPECT_TRUE(has_error(errors, 6, 49, "unknown key 'extra'"));
  EXPECT_EQ(errors.size(), 4u) << demir::test::listing(errors);
}

TEST_F(PluginValidation, TaskTypeParametersAreCheckedByThePlugin) {
  const auto config = config_from(kBase + "task_types:\n  probe: {requre: [gripper]}\n");
  const auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader, MissingPlugin::skip); });
  EXPECT_TRUE(has_error(errors, 11, 11, "unknown key 'requre'; did you mean 'require'?"));
}

TEST_F(PluginValidation, DefaultAndOverriddenCostFunctions) {
  auto config = config_from(kBase + "task_types:\n  probe: {cost_function: nowhere}\n");
  auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader, MissingPlugin::error); });
  EXPECT_TRUE(has_error(errors, 4, 21, "no cost_function plugin with id 'nowhere'"))
      << "the task type's default is looked up where the type is named";
  config = config_from(kBase + "cost_functions:\n  probe: {id: probe-cost, params: {scael: 2}}\n");
  errors = errors_of([&] { (void)demir::validate_plugins(config, loader, MissingPlugin::skip); });
  EXPECT_TRUE(has_error(errors, 11, 36, "unknown key 'scael'; did you mean 'scale'?"));
}

TEST_F(PluginValidation, TaskTypeCapabilitiesJoinTheStaffingCheck) {
  // r1 has a camera, so requiring one passes; nobody has a gripper.
  auto config = config_from(kBase + "task_types:\n  probe: {require: [camera]}\n");
  EXPECT_EQ(demir::validate_plugins(config, loader, MissingPlugin::skip).size(), 3u);
  config = config_from(kBase + "task_types:\n  probe: {require: [gripper]}\n");
  const auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader, MissingPlugin::skip); });
  EXPECT_TRUE(has_error(errors, 4, 7, "task 'a' needs 1 robot with [gripper], but no robot of the team has them"));
  EXPECT_TRUE(has_error(errors, 5, 7, "task 'b' needs 1 robot with [gripper]"));
  EXPECT_EQ(errors.size(), 2u) << demir::test::listing(errors);
}

}  // namespace
