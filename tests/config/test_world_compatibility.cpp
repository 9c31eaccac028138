// World and task compatibility: a task whose type needs what the run's world does not provide
// (TaskType::world_needs() against WorldModel::features()) is refused at the task's `type`, with
// what is missing; the real plugins of the build tree.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

namespace {

using demir::test::errors_of;
using demir::test::has_error;

std::vector<demir::InputError> validate(const std::string& world, const std::string& task) {
  const std::string text =
      "mission:\n"                                                                          // 1
      "  arena: {size: [3, 3]}\n"                                                           // 2
      "  zones: [{id: dock, center: [2.5, 2.5], size: [0.4, 0.4]}]\n"                       // 3
      "  objects: [{id: can, kind: item, pose: {position: [0.5, 0.5]}},\n"                  // 4
      "            {id: box, kind: box, pose: {position: [1.5, 1.5]}, size: [0.1, 0.1]}]\n" // 5
      "  tasks:\n"                                                                          // 6
      "    - " + task + "\n"                                                                // 7
      "team: [{id: r1, capabilities: [gripper, camera]}, {id: r2, capabilities: [gripper]}]\n"
      "world: " + world + "\n";
  demir::PluginLoader loader;
  const auto config = demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
  return errors_of([&] { (void)demir::validate_plugins(config, loader); });
}

const std::string kDeliver = "{id: bring, type: deliver, relinfo: {object: can, target: dock}}";
const std::string kPush = "{id: shove, type: push, relinfo: {object: box, target: dock}}";

TEST(WorldCompatibility, GripperTaskInAWorldWithoutSpaceIsRefused) {
  const auto errors = validate("abstract", kDeliver);
  EXPECT_TRUE(has_error(errors, 7, 25,
                        "task 'bring': a 'deliver' task needs space and a gripper, which world 'abstract' does not "
                        "provide (it provides nothing)"));
  EXPECT_EQ(errors.size(), 1u) << demir::test::listing(errors);
}

TEST(WorldCompatibility, PushInAWorldWithoutMovableObjectsIsRefused) {
  const auto errors = validate("kinematic", kPush);
  EXPECT_TRUE(has_error(errors, 7, 25,
                        "task 'shove': a 'push' task needs proximity sensors and movable objects (pushing), which "
                        "world 'kinematic' does not provide (it provides space and a gripper)"));
  EXPECT_EQ(errors.size(), 1u) << demir::test::listing(errors);
}

TEST(WorldCompatibility, PossibleCombinationsPass) {
  EXPECT_TRUE(validate("kinematic", kDeliver).empty()) << demir::test::listing(validate("kinematic", kDeliver));
  EXPECT_TRUE(validate("box2d", kPush).empty()) << demir::test::listing(validate("box2d", kPush));
  // work needs nothing of the world: PSPLIB schedules run in `abstract`.
  const std::string work = "{id: job, type: work, relinfo: {duration: 2, location: [1, 1]}}";
  EXPECT_TRUE(validate("abstract", work).empty()) << demir::test::listing(validate("abstract", work));
}

}  // namespace
