// Every file shipped under missions/ and configs/ loads, validates, and passes the checks of
// the plugins it names. Files are globbed when the test runs; a plugin not built yet is
// reported as a skip, never silently passed.
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_files() {
  std::vector<std::string> out;
  for (const char* dir : {"missions", "configs"}) {
    const fs::path root = fs::path(DEMIR_SOURCE_DIR) / dir;
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root, ec))
      if (e.is_regular_file() && (e.path().extension() == ".yaml" || e.path().extension() == ".yml"))
        out.push_back(fs::relative(e.path(), DEMIR_SOURCE_DIR).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedFiles, TheWarmupExamplesExist) {
  const auto files = shipped_files();
  EXPECT_NE(std::find(files.begin(), files.end(), "missions/warmup.yaml"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), "configs/warmup.yaml"), files.end());
}

class ShippedFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedFile, LoadsAndValidates) {
  const std::string path = (fs::path(DEMIR_SOURCE_DIR) / GetParam()).string();
  std::vector<std::string> skipped;
  try {
    const YAML::Node root = demir::load_yaml_file(path);
    demir::PluginLoader loader;
    if (demir::detect_input_kind(root) == demir::InputKind::run_config) {
      const demir::RunConfig config = demir::parse_run_config(demir::Params(root, path));
      EXPECT_FALSE(config.team.robots.empty());
      skipped = demir::validate_plugins(config, loader, demir::MissingPlugin::skip);
    } else {
      const demir::Mission mission = demir::parse_mission(demir::Params(root, path));
      EXPECT_GT(mission.size(), 0u);
      skipped = demir::validate_plugins(mission, loader, demir::MissingPlugin::skip);
    }
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  if (!skipped.empty()) {
    std::string list;
    for (const auto& s : skipped) list += " " + s;
    GTEST_SKIP() << "validated without these plugins, not built yet:" << list;
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Examples, ShippedFile, ::testing::ValuesIn(shipped_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ShippedFile);

}  // namespace
