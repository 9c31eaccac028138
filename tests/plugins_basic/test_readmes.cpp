// Each plugin's README gives the same YAML block as its manifest (`demir plugins describe`).
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

std::string yaml_block(const std::string& readme) {
  std::ifstream in(readme);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::string open = "```yaml\n";
  const auto a = text.find(open);
  if (a == std::string::npos) return "";
  const auto b = text.find("```", a + open.size());
  return b == std::string::npos ? "" : text.substr(a + open.size(), b - a - open.size());
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

TEST(PluginReadmes, YamlBlockMatchesTheManifest) {
  demir::PluginLoader loader;
  for (const auto& [id, folder] : std::vector<std::pair<std::string, std::string>>{
           {"kinematic", "world/kinematic"}, {"abstract", "world/abstract"}, {"work", "task/work"},
           {"travel-time", "cost/travel_time"}}) {
    const auto& rec = loader.find(id);
    const std::string block = yaml_block(std::string(DEMIR_PLUGINS_DIR) + "/" + folder + "/README.md");
    ASSERT_FALSE(block.empty()) << folder << "/README.md has no ```yaml block";
    EXPECT_EQ(trimmed(block), trimmed(rec.example_yaml)) << folder;
  }
}

}  // namespace
