#pragma once
// Shared by every contract suite: "validate equals run" for a plugin's parameters. `demir
// validate` runs only the plugin's validate_params(); a run creates the plugin. So, for the
// manifest's example block, for a misspelt key and for each example key set to each of a series
// of bad values, validate_params() must refuse exactly what creating the plugin refuses, with the
// same message; an unknown key is refused at FILE:LINE:COL with the nearest known key suggested.
// A suite adds the tests with DEMIR_PARAMS_CONTRACT_TESTS(Suite, kind).
#include <demir/config/params.hpp>
#include <demir/config/run_config.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

namespace demir::contract {

// The parameter block of the plugin's manifest example: `<kind>: {id, params}` for a transport,
// a world or a tie-break rule, `cost_functions: {<type>: {id, params}}` for a cost function,
// `task_types: {<id>: {...}}` for a task type. An empty block when the example gives none.
inline Params example_params(PluginLoader& loader, plugin::Kind kind, const std::string& id) {
  const std::string text = loader.find(kind, id).example_yaml;
  const YAML::Node root = load_yaml_string(text, "<example_yaml>");
  // A node is copied, never assigned: assigning yaml-cpp nodes writes through to what they name.
  const auto find = [&]() -> YAML::Node {
    if (kind == plugin::Kind::task_type) return root["task_types"] ? root["task_types"][id] : YAML::Node();
    if (kind == plugin::Kind::cost_function) {
      if (root["cost_functions"] && root["cost_functions"].IsMap())
        for (const auto& kv : root["cost_functions"])
          if (kv.second.IsMap() && kv.second["id"] && kv.second["id"].Scalar() == id) return kv.second["params"];
      return YAML::Node();
    }
    const char* key = kind == plugin::Kind::transport ? "transport" : kind == plugin::Kind::world_model ? "world" : "tie_break";
    return root[key] && root[key].IsMap() ? root[key]["params"] : YAML::Node();
  };
  const YAML::Node found = find();
  const YAML::Node block = found.IsDefined() && !found.IsNull() ? found : YAML::Node(YAML::NodeType::Map);
  return Params(block, "<example_yaml>");
}

// A node as one line of YAML (flow style), to put after `key: `.
inline std::string flow(const YAML::Node& n) {
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

// The refusal's text, "" when accepted.
inline std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputErrors& e) {
    return e.what();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// `base` with `key` set to the YAML value `value` (added when absent), read from its own text
// so that every node has a place.
inline Params with_value(const Params& base, const std::string& key, const std::string& value, bool drop = false,
                         const std::string& drop_key = {}) {
  YAML::Node n = YAML::Clone(base.node());
  if (drop) n.remove(drop_key);
  YAML::Emitter out;
  out << n;
  std::string text = n.size() == 0 ? std::string() : std::string(out.c_str()) + "\n";
  text += key + ": " + value + "\n";
  return Params(load_yaml_string(text, "<contract-params>"), "<contract-params>");
}

inline void expect_example_accepted(plugin::Kind kind) {
  const auto& id = PluginUnderTest::get().id;
  auto loader = PluginUnderTest::get().loader();
  const Params example = example_params(*loader, kind, id);
  EXPECT_EQ(refusal([&] { loader->validate_params(kind, id, example); }), "")
      << "validate_params() refused the manifest's example block";
  EXPECT_EQ(refusal([&] { (void)loader->create(kind, id, example); }), "") << "the manifest's example block cannot be created";
}

inline void expect_misspelt_key_refused(plugin::Kind kind) {
  const auto& id = PluginUnderTest::get().id;
  auto loader = PluginUnderTest::get().loader();
  const Params example = example_params(*loader, kind, id);
  const auto keys = example.keys();
  // The first key with its last letter doubled (`latency` → `latencyy`), in place of the key.
  const std::string key = keys.empty() ? std::string("no_such_parameter_zz") : keys.front() + keys.front().back();
  const Params bad = keys.empty() ? with_value(example, key, "1")
                                  : with_value(example, key, flow(example.node()[keys.front()]), true, keys.front());
  try {
    loader->validate_params(kind, id, bad);
    ADD_FAILURE() << "validate_params() accepted the unknown key '" << key << "'";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(key), std::string::npos) << "the refusal should name the key: " << what;
    if (!keys.empty()) {
      EXPECT_NE(what.find("'" + keys.front() + "'"), std::string::npos) << "the refusal should suggest '" << keys.front()
                                                                         << "': " << what;
    }
    EXPECT_EQ(e.where().file, "<contract-params>") << what;
    EXPECT_GT(e.where().line, 0) << what;
    EXPECT_GT(e.where().column, 0) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "refused, but not as an InputError at the key: " << e.what();
  }
}

inline void expect_validate_equals_create(plugin::Kind kind) {
  const auto& id = PluginUnderTest::get().id;
  auto loader = PluginUnderTest::get().loader();
  const Params example = example_params(*loader, kind, id);
  auto keys = example.keys();
  if (keys.empty()) keys.push_back("no_such_parameter_zz");
  const std::vector<std::string> values{".nan", ".inf", "-.inf", "-1", "0", "1.5", "1e300", "-1e300", "high", "''",
                                        "[1, 2]", "{a: 1}", "~", "true", "99999999999999999999"};
  int refused = 0;
  for (const auto& key : keys)
    for (const auto& value : values) {
      const Params p = with_value(example, key, value, example.has(key), key);
      const std::string by_validate = refusal([&] { loader->validate_params(kind, id, p); });
      // Creation runs validate_params() and then the constructor: a constructor that refuses
      // what validate_params() let through is what `demir run` would refuse and `demir validate`
      // would not.
      const std::string by_create = refusal([&] { (void)loader->create(kind, id, p); });
      EXPECT_EQ(by_validate, by_create) << key << ": " << value;
      refused += !by_validate.empty();
    }
  ::testing::Test::RecordProperty("bad_blocks_refused", refused);
}

}  // namespace demir::contract

// The three tests, in a suite of their own named SUITE.
#define DEMIR_PARAMS_CONTRACT_TESTS(SUITE, KIND)                                                   \
  TEST(SUITE, ExampleParametersAreAccepted) { ::demir::contract::expect_example_accepted(KIND); } \
  TEST(SUITE, MisspeltKeyIsRefusedWithTheNearest) { ::demir::contract::expect_misspelt_key_refused(KIND); } \
  TEST(SUITE, ValidateParamsRefusesWhatCreationRefuses) { ::demir::contract::expect_validate_equals_create(KIND); }
