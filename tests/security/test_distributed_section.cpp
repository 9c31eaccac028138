// The run config's `distributed:` section: the kernel keeps it as written (the distributed tools
// validate it), and refuses only a section that is not a mapping.
#include <demir/config/run_config.hpp>
#include <demir/core/error.hpp>

#include <gtest/gtest.h>

namespace {

demir::RunConfig config_from(const std::string& text) {
  return demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
}

const std::string kBase =
    "mission:\n  tasks: [{id: a, type: work}]\n"
    "team: [{id: r1}]\n";

TEST(DistributedSection, IsKeptAsWrittenWithItsLocation) {
  const demir::RunConfig c = config_from(kBase + "distributed:\n  curve: {robot_keys_dir: keys}\n");
  ASSERT_TRUE(c.distributed.is_map());
  EXPECT_EQ(c.distributed.child("curve").string("robot_keys_dir", ""), "keys");
  EXPECT_EQ(c.distributed.location("curve").line, 5);
  EXPECT_EQ(c.distributed.file(), "c.yaml");
}

TEST(DistributedSection, AbsentIsEmpty) {
  const demir::RunConfig c = config_from(kBase);
  EXPECT_TRUE(c.distributed.empty());
}

TEST(DistributedSection, NonMappingIsRefusedAtItsValue) {
  try {
    (void)config_from(kBase + "distributed: [1, 2]\n");
    FAIL() << "a list as 'distributed' was accepted";
  } catch (const std::runtime_error& e) {  // InputError or InputErrors
    const std::string what = e.what();
    EXPECT_NE(what.find("c.yaml:4:14"), std::string::npos) << what;
    EXPECT_NE(what.find("'distributed': expected a mapping, found a list"), std::string::npos) << what;
  }
}

}  // namespace
