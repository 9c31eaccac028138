// The plugin loader against real shared libraries: the shipped GPR plugin, and one broken
// library per refusal path. Every refusal must explain itself and never crash the host.
#include <demir/config/params.hpp>
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/plugin/loader.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

using demir::PluginError;
using demir::PluginLoader;
using demir::plugin::Kind;
using testing::HasSubstr;

namespace {

const demir::PluginRejection* rejection(PluginLoader& l, const std::string& file_part) {
  for (const auto& r : l.rejected())
    if (r.file.filename().string().find(file_part) != std::string::npos) return &r;
  return nullptr;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

demir::Params yaml(const std::string& text) { return demir::Params(YAML::Load(text), "test.yaml"); }

}  // namespace

TEST(PluginLoader, FindsAndCreatesTheShippedGprPlugin) {
  PluginLoader loader({SHIPPED_PLUGIN_DIR});
  const auto& rec = loader.find(Kind::tie_break_rule, "gpr");
  EXPECT_EQ(rec.id, "gpr");
  EXPECT_EQ(rec.kind, Kind::tie_break_rule);
  EXPECT_FALSE(rec.description.empty());
  EXPECT_THAT(rec.example_yaml, HasSubstr("cost_epsilon"));
  auto rule = loader.create<demir::TieBreakRule>("gpr", {});
  ASSERT_TRUE(rule);
  EXPECT_TRUE(rule->wins({"a", 3, 10.0, "r1"}, {"b", 2, 1.0, "r0"}));
}

TEST(PluginLoader, ObjectOutlivesTheLoader) {
  std::shared_ptr<demir::TieBreakRule> rule;
  {
    PluginLoader loader({SHIPPED_PLUGIN_DIR});
    rule = loader.create<demir::TieBreakRule>("gpr", {});
  }
  // The loader is gone; the library must still be mapped because `rule` holds it.
  EXPECT_TRUE(rule->wins({"a", 1, 1.0, "r1"}, {"b", 1, 2.0, "r0"}));
}

TEST(PluginLoader, RefusesWrongAbiVersion) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const auto* r = rejection(loader, "wrong_abi");
  ASSERT_NE(r, nullptr);
  EXPECT_THAT(r->reason, HasSubstr("wrong ABI version 99"));
  EXPECT_THAT(r->reason, HasSubstr("this demir speaks " + std::to_string(demir::plugin::kAbiVersion)));
  const std::string msg = error_of([&] { loader.find(Kind::tie_break_rule, "wrong-abi"); });
  EXPECT_THAT(msg, HasSubstr("no tie_break_rule plugin with id 'wrong-abi'"));
  EXPECT_THAT(msg, HasSubstr("libdemir_test_wrong_abi.so: wrong ABI version 99"));
  EXPECT_THAT(msg, HasSubstr(BROKEN_PLUGIN_DIR));
}

TEST(PluginLoader, RefusesWrongInfoSize) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const auto* r = rejection(loader, "wrong_size");
  ASSERT_NE(r, nullptr);
  EXPECT_THAT(r->reason, HasSubstr("manifest size"));
  EXPECT_THAT(r->reason, HasSubstr("rebuild the plugin"));
}

TEST(PluginLoader, RefusesLibraryWithoutManifest) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const auto* r = rejection(loader, "no_manifest");
  ASSERT_NE(r, nullptr);
  EXPECT_THAT(r->reason, HasSubstr("no manifest"));
  EXPECT_THAT(r->reason, HasSubstr("demir_plugin_info"));
}

TEST(PluginLoader, RefusesFileThatIsNotALibrary) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const auto* r = rejection(loader, "not_a_library");
  ASSERT_NE(r, nullptr);
  EXPECT_THAT(r->reason, HasSubstr("not a loadable library"));
}

TEST(PluginLoader, ReportsAThrowingFactoryAsAPluginError) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  try {
    (void)loader.create<demir::TieBreakRule>("throwing", {});
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tie_break_rule plugin 'throwing'"));
    EXPECT_THAT(e.what(), HasSubstr("failed to start: cannot open /dev/robot0"));
    EXPECT_THAT(e.what(), HasSubstr("libdemir_test_throwing_factory.so"));
  }
}

TEST(PluginLoader, PassesParameterErrorsThroughWithTheirLocation) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  try {
    (void)loader.create<demir::TieBreakRule>("strict", yaml("{threshhold: 2}"));
    FAIL() << "expected an InputError";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 2);
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'threshhold'; did you mean 'threshold'?"));
  }
  try {
    (void)loader.create<demir::TieBreakRule>("strict", yaml("{threshold: -1}"));
    FAIL() << "expected an InputError";
  } catch (const demir::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("test.yaml:1:13: 'threshold': expected a non-negative number (s)"));
  }
}

TEST(PluginLoader, DuplicateIdFirstOnPathWinsAndTheOtherIsReported) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const auto& rec = loader.find(Kind::tie_break_rule, "twin");
  EXPECT_EQ(rec.version, "1.0.0");  // duplicate_a sorts first
  const auto* r = rejection(loader, "duplicate_b");
  ASSERT_NE(r, nullptr);
  EXPECT_THAT(r->reason, HasSubstr("duplicate id 'twin'"));
  EXPECT_THAT(r->reason, HasSubstr("libdemir_test_duplicate_a.so"));
}

TEST(PluginLoader, RefusesThePluginOfTheWrongKind) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  const std::string msg = error_of([&] { (void)loader.create<demir::TieBreakRule>("zero-cost", {}); });
  EXPECT_THAT(msg, HasSubstr("no tie_break_rule plugin with id 'zero-cost'"));
  EXPECT_THAT(msg, HasSubstr("'zero-cost' is a cost_function plugin"));
  auto cost = loader.create<demir::CostFunction>("zero-cost", {});
  EXPECT_TRUE(cost);
}

TEST(PluginLoader, UnknownIdSuggestsTheNearestAndListsWhatExists) {
  PluginLoader loader({SHIPPED_PLUGIN_DIR, "/nonexistent/demir/plugins"});
  const std::string msg = error_of([&] { loader.find(Kind::tie_break_rule, "gpt"); });
  EXPECT_THAT(msg, HasSubstr("no tie_break_rule plugin with id 'gpt'; did you mean 'gpr'?"));
  EXPECT_THAT(msg, HasSubstr("available tie_break_rule plugins: gpr"));
  EXPECT_THAT(msg, HasSubstr("/nonexistent/demir/plugins (absent)"));
}

TEST(PluginLoader, UsablePluginsInABrokenFolderStillLoad) {
  PluginLoader loader({BROKEN_PLUGIN_DIR});
  std::vector<std::string> ids;
  for (const auto& r : loader.plugins()) ids.push_back(r.id);
  EXPECT_THAT(ids, testing::UnorderedElementsAre("zero-cost", "throwing", "strict", "twin"));
  EXPECT_GE(loader.rejected().size(), 5u);  // wrong abi, wrong size, no manifest, not a library, duplicate
}

TEST(PluginLoader, SearchPathHonoursTheEnvironmentFirst) {
  ::setenv("DEMIR_PLUGIN_PATH", "/tmp/first:/tmp/second", 1);
  const auto path = PluginLoader::default_search_path();
  ::unsetenv("DEMIR_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], "/tmp/first");
  EXPECT_EQ(path[1], "/tmp/second");
  EXPECT_NE(std::find(path.begin(), path.end(), std::filesystem::path(SHIPPED_PLUGIN_DIR)), path.end());
}
