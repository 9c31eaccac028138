// `distributed.curve`: what the world and an agent read, relative paths, and every refusal at
// the config value that caused it.
#include "security/curve_config.hpp"
#include "temp_dir.hpp"

#include <demir/config/run_config.hpp>
#include <demir/core/error.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using demir::distributed::CurveKeyPair;
using demir::test::TempDir;

#define REQUIRE_CURVE() \
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)"

const std::vector<std::string> kTeam{"r1", "r2"};

// A folder with keys/ for the world, r1 and r2, and a config file written next to it.
class CurveConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)";
    fs::create_directories(dir / "keys");
    for (const std::string id : {"world", "r1", "r2"}) {
      pairs[id] = demir::distributed::generate_curve_keypair();
      demir::distributed::write_curve_keypair(dir / "keys", id, pairs[id], false);
    }
  }
  // `curve` is the block's body, indented under "  curve:" (line 2 on).
  demir::Params distributed(const std::string& curve) {
    const fs::path file = dir / "run.yaml";
    std::ofstream(file) << "distributed:\n  curve:\n" << curve;
    return demir::Params(demir::load_yaml_file(file.string()), file.string()).child("distributed");
  }
  std::string config() const { return (dir / "run.yaml").string(); }

  TempDir dir;
  std::map<std::string, CurveKeyPair> pairs;
};

// Every error message of what `f` throws, one a line.
template <class F>
std::string errors_of(F&& f) {
  try {
    f();
  } catch (const demir::InputErrors& e) {
    std::string out;
    for (const auto& x : e.errors()) out += std::string(x.what()) + "\n";
    return out;
  } catch (const demir::InputError& e) {
    return std::string(e.what()) + "\n";
  }
  return "";
}

const std::string kDirForm =
    "    world_secret_key: keys/world.key\n"
    "    world_public_key: keys/world.pub\n"
    "    robot_keys_dir: keys\n";

TEST_F(CurveConfig, AbsentBlockMeansCurveOff) {
  const demir::Params none = demir::Params(demir::load_yaml_string("other: 1\n", "x.yaml"), "x.yaml");
  EXPECT_FALSE(demir::distributed::read_world_curve(none, kTeam).has_value());
  EXPECT_FALSE(demir::distributed::read_agent_curve(none, "r1").has_value());
  EXPECT_FALSE(demir::distributed::read_world_curve(demir::Params(), kTeam).has_value());
}

TEST_F(CurveConfig, WorldReadsItsPairAndEveryRobotFromTheKeysFolder) {
  const auto w = demir::distributed::read_world_curve(distributed(kDirForm), kTeam);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->world.secret_key, pairs["world"].secret_key);
  EXPECT_EQ(w->world.public_key, pairs["world"].public_key);
  ASSERT_EQ(w->robots.size(), 2u);
  EXPECT_EQ(w->robots.at("r1"), pairs["r1"].public_key);
  EXPECT_EQ(w->robots.at("r2"), pairs["r2"].public_key);
}

TEST_F(CurveConfig, WorldReadsAnExplicitRobotsMapping) {
  const auto w = demir::distributed::read_world_curve(distributed("    world_secret_key: keys/world.key\n"
                                                                  "    world_public_key: keys/world.pub\n"
                                                                  "    robots: {r1: keys/r1.pub, r2: keys/r2.pub}\n"),
                                                      kTeam);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->robots.at("r1"), pairs["r1"].public_key);
  EXPECT_EQ(w->robots.at("r2"), pairs["r2"].public_key);
}

TEST_F(CurveConfig, AgentReadsTheWorldsPublicKeyAndItsOwnSecretOnly) {
  // An agent's machine holds neither the world's secret nor other robots' keys.
  fs::remove(dir / "keys/world.key");
  fs::remove(dir / "keys/r2.key");
  const auto a = demir::distributed::read_agent_curve(distributed(kDirForm), "r1");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->world_public, pairs["world"].public_key);
  EXPECT_EQ(a->own.secret_key, pairs["r1"].secret_key);
  EXPECT_EQ(a->own.public_key, pairs["r1"].public_key);
  EXPECT_EQ(demir::distributed::default_agent_key_file(distributed(kDirForm), "r1"), dir / "keys/r1.key");
}

TEST_F(CurveConfig, AgentDefaultKeyFromTheRobotsMappingAndKeyOverride) {
  const demir::Params d = distributed("    world_public_key: keys/world.pub\n    robots: {r1: keys/r1.pub, r2: keys/r2.pub}\n");
  EXPECT_EQ(demir::distributed::default_agent_key_file(d, "r2"), dir / "keys/r2.key");
  EXPECT_EQ(demir::distributed::read_agent_curve(d, "r2")->own.secret_key, pairs["r2"].secret_key);
  // --key wins: r2's process run with r1's key (what a spoofing test needs).
  const auto a = demir::distributed::read_agent_curve(d, "r2", dir / "keys/r1.key");
  EXPECT_EQ(a->own.public_key, pairs["r1"].public_key);
  const std::string msg = errors_of([&] { (void)demir::distributed::read_agent_curve(d, "r9"); });
  EXPECT_NE(msg.find(config() + ":4:13: 'robots': no entry for robot 'r9', so its secret key file is unknown (give it with --key)"),
            std::string::npos)
      << msg;
}

TEST_F(CurveConfig, AgentWithoutItsDefaultKeyIsToldWhereItLooked) {
  fs::remove(dir / "keys/r1.key");
  const std::string msg = errors_of([&] { (void)demir::distributed::read_agent_curve(distributed(kDirForm), "r1"); });
  EXPECT_NE(msg.find((dir / "keys/r1.key").string() + ": cannot read a key: No such file or directory (robot 'r1''s default secret key; give another with --key)"),
            std::string::npos)
      << msg;
}

TEST_F(CurveConfig, ShapeErrorsAreReportedTogetherAtTheirLocations) {
  const std::string msg = errors_of([&] {
    (void)demir::distributed::read_world_curve(distributed("    world_secret_kye: keys/world.key\n"
                                                           "    robot_keys_dir: keys\n"
                                                           "    robots: {r1: keys/r1.pub}\n"),
                                               kTeam);
  });
  EXPECT_NE(msg.find(config() + ":3:5: unknown key 'world_secret_kye'; did you mean 'world_secret_key'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find(config() + ":3:5: missing required field 'world_public_key'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(config() + ":5:13: 'robots' and 'robot_keys_dir' both given; use one of them"), std::string::npos) << msg;
}

TEST_F(CurveConfig, NotAMappingAndNoRobotKeys) {
  std::string msg = errors_of([&] {
    const fs::path file = dir / "run.yaml";
    std::ofstream(file) << "distributed:\n  curve: keys\n";
    (void)demir::distributed::read_world_curve(demir::Params(demir::load_yaml_file(file.string()), file.string()).child("distributed"), kTeam);
  });
  EXPECT_NE(msg.find(config() + ":2:10: 'curve': expected a mapping"), std::string::npos) << msg;
  msg = errors_of([&] {
    (void)demir::distributed::read_world_curve(distributed("    world_secret_key: keys/world.key\n    world_public_key: keys/world.pub\n"), kTeam);
  });
  EXPECT_NE(msg.find(config() + ":3:5: missing 'robot_keys_dir' (a folder of <robot>.pub files) or 'robots'"), std::string::npos) << msg;
}

TEST_F(CurveConfig, RobotsMappingMustCoverTheTeamAndNothingElse) {
  const std::string msg = errors_of([&] {
    (void)demir::distributed::read_world_curve(distributed("    world_secret_key: keys/world.key\n"
                                                           "    world_public_key: keys/world.pub\n"
                                                           "    robots: {r1: keys/r1.pub, r3: keys/r2.pub}\n"),
                                               kTeam);
  });
  EXPECT_NE(msg.find(config() + ":5:31: 'robots': 'r3' is not a robot of the team; did you mean 'r1'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find(config() + ":5:13: 'robots': no public key for r2 (every robot of the team needs one to join)"), std::string::npos) << msg;
}

TEST_F(CurveConfig, BadKeyFilesAreReportedAtTheValueThatNamesThem) {
  std::ofstream(dir / "keys/r2.pub") << "not a key\n";
  fs::remove(dir / "keys/world.key");
  const std::string msg = errors_of([&] { (void)demir::distributed::read_world_curve(distributed(kDirForm), kTeam); });
  EXPECT_NE(msg.find(config() + ":3:23: " + (dir / "keys/world.key").string() +
                     ": cannot read a key: No such file or directory (named by 'world_secret_key')"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find(config() + ":5:21: " + (dir / "keys/r2.pub").string() +
                     ": expected a 40-character Z85 CURVE key, found 9 characters (robot 'r2', from 'robot_keys_dir')"),
            std::string::npos)
      << msg;
}

TEST_F(CurveConfig, MismatchedWorldPairAndSharedKeysAreRefused) {
  // world.pub replaced by r1's public key: not the world secret's half, and shared with r1.
  fs::copy_file(dir / "keys/r1.pub", dir / "keys/world.pub", fs::copy_options::overwrite_existing);
  const std::string msg = errors_of([&] { (void)demir::distributed::read_world_curve(distributed(kDirForm), kTeam); });
  EXPECT_NE(msg.find(config() + ":4:23: 'world_public_key' is not the public half of 'world_secret_key'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(config() + ":5:21: robot 'r1' has the same public key as the world; every principal needs its own pair"),
            std::string::npos)
      << msg;
}

TEST_F(CurveConfig, MissingKeysFolder) {
  const std::string msg = errors_of([&] {
    (void)demir::distributed::read_world_curve(distributed("    world_secret_key: keys/world.key\n"
                                                           "    world_public_key: keys/world.pub\n"
                                                           "    robot_keys_dir: nowhere\n"),
                                               kTeam);
  });
  EXPECT_NE(msg.find(config() + ":5:21: 'robot_keys_dir': folder " + (dir / "nowhere").string() + " not found"), std::string::npos) << msg;
}

// Through the real run-config loader: the section arrives intact with its file, so relative
// key paths resolve against the config's folder.
TEST_F(CurveConfig, FromALoadedRunConfig) {
  const fs::path file = dir / "run.yaml";
  std::ofstream(file) << "mission:\n  tasks: [{id: a, type: work}]\nteam: [{id: r1}, {id: r2}]\n"
                         "distributed:\n  curve:\n" << kDirForm;
  const demir::RunConfig c = demir::load_run_config(file.string());
  const auto w = demir::distributed::read_world_curve(c.distributed, kTeam);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->robots.at("r2"), pairs["r2"].public_key);
}

}  // namespace
