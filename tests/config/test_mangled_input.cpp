// Bad input never crashes: the shipped examples, mangled in many seeded ways, are either read
// or refused with InputErrors that carry a place — never another exception, never a hang.
#include <demir/config/run_config.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Character-level damage biased toward YAML's structure: cut, duplicate, swap, or insert
// punctuation that changes meaning (':', '-', '[', '&', '*', ...).
std::string mangle(std::string text, std::mt19937& rng) {
  static const std::string alphabet = ":-[]{},&*!|>'\"#?~ \n\t0.9ex";
  const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1);
    const std::size_t at = pos(rng);
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0: text.erase(at, std::uniform_int_distribution<std::size_t>(1, 12)(rng)); break;
      case 1: text.insert(at, text.substr(pos(rng), 10)); break;
      case 2: std::swap(text[at], text[pos(rng)]); break;
      default: text.insert(at, 1, alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)]);
    }
  }
  return text;
}

void read_or_refuse(const std::string& text, bool as_config, int& refused) {
  try {
    const demir::Params root(demir::load_yaml_string(text, "mangled.yaml"), "mangled.yaml");
    if (as_config) {
      const auto c = demir::parse_run_config(root);
      EXPECT_FALSE(c.team.robots.empty());
    } else {
      const auto m = demir::parse_mission(root);
      EXPECT_GT(m.size(), 0u);
    }
  } catch (const demir::InputErrors& e) {
    ++refused;
    ASSERT_FALSE(e.errors().empty());
    for (const auto& x : e.errors()) EXPECT_FALSE(x.message().empty());
  } catch (const demir::InputError& e) {
    ++refused;
    EXPECT_FALSE(e.where().file.empty()) << e.what();
  }
  // Anything else escapes and fails the test with its message.
}

TEST(MangledInput, MissionIsReadOrRefusedCleanly) {
  const std::string good = slurp(DEMIR_SOURCE_DIR "/missions/warmup.yaml");
  ASSERT_FALSE(good.empty());
  std::mt19937 rng(2024);
  int refused = 0;
  for (int i = 0; i < 500; ++i) read_or_refuse(mangle(good, rng), false, refused);
  EXPECT_GT(refused, 50) << "the mangling must actually break files";
}

TEST(MangledInput, ConfigWithInlineMissionIsReadOrRefusedCleanly) {
  // Inline, so that damage can reach the mission too without a second file.
  std::string mission = slurp(DEMIR_SOURCE_DIR "/missions/warmup.yaml");
  std::string indented;
  std::istringstream in(mission);
  for (std::string line; std::getline(in, line);) indented += "  " + line + "\n";
  const std::string good = "team:\n  - {id: r1, capabilities: [camera, gripper]}\n  - {id: r2, capabilities: [gripper]}\n"
                           "world: {id: kinematic, params: {reach: 0.05}}\nseed: 3\nagent: {heartbeat_period: 1}\n"
                           "mission:\n" + indented;
  {
    int refused = 0;
    read_or_refuse(good, true, refused);
    ASSERT_EQ(refused, 0) << "the unmangled config must be valid";
  }
  std::mt19937 rng(7);
  int refused = 0;
  for (int i = 0; i < 500; ++i) read_or_refuse(mangle(good, rng), true, refused);
  EXPECT_GT(refused, 50);
}

}  // namespace
