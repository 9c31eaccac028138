// validate equals run for plugin parameters: validate_plugins() runs each plugin's own
// validate_params(), the transport's included (it is never created at validation), against the
// real plugins of the build tree.
#include "expect_errors.hpp"

#include <demir/config/run_config.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/plugin/loader.hpp>

namespace {

using demir::test::errors_of;
using demir::test::has_error;

demir::RunConfig config_from(const std::string& text) {
  return demir::parse_run_config(demir::Params(demir::load_yaml_string(text, "c.yaml"), "c.yaml"));
}

const std::string kHead =
    "mission:\n"                                                   // 1
    "  tasks: [{id: a, type: work, relinfo: {duration: 1}}]\n"    // 2
    "team: [{id: r1}]\n"                                           // 3
    "world: kinematic\n";                                          // 4

struct PluginParams : ::testing::Test {
  demir::PluginLoader loader;
  // The errors validation gives the config, and checks that creating the transport as a run
  // does refuses it with the same first message.
  std::vector<demir::InputError> refused(const std::string& transport_line) {
    const auto config = config_from(kHead + transport_line);
    const auto errors = errors_of([&] { (void)demir::validate_plugins(config, loader); });
    const auto at_run = errors_of([&] { (void)loader.create<demir::Transport>(config.transport.id, config.transport.params); });
    EXPECT_FALSE(at_run.empty()) << "creating the transport accepted it";
    if (!errors.empty() && !at_run.empty()) {
      EXPECT_STREQ(errors.front().what(), at_run.front().what());
    }
    return errors;
  }
};

TEST_F(PluginParams, TransportParamsAreCheckedAtValidation) {
  EXPECT_TRUE(has_error(refused("transport: {id: zmq_radio, params: {loss: 1.5}}\n"), 5, 43,
                        "'loss' is a probability and must be in [0, 1], got 1.5"));
  EXPECT_TRUE(has_error(refused("transport: {id: zmq_radio, params: {latency: .nan}}\n"), 5, 46,
                        "'latency': expected a finite number (s), found .nan"));
  EXPECT_TRUE(has_error(refused("transport: {id: zmq_radio, params: {loss: \"high\"}}\n"), 5, 43,
                        "'loss': expected a number (probability), found 'high'"));
  EXPECT_TRUE(has_error(refused("transport: {id: zmq_radio, params: {lattency: 0.1}}\n"), 5, 37,
                        "unknown key 'lattency'; did you mean 'latency'?"));
  EXPECT_TRUE(has_error(refused("transport: {id: ideal, params: {duplicate: -0.5}}\n"), 5, 44,
                        "'duplicate': expected a non-negative number (probability), found -0.5"));
  EXPECT_TRUE(has_error(refused("transport: {id: zmq_radio, params: {mode: listen}}\n"), 5, 43, "'mode' must be 'bind'"));
}

TEST_F(PluginParams, GoodTransportParamsPass) {
  const auto config = config_from(kHead + "transport: {id: zmq_radio, params: {loss: 0.2, latency: 0.05}}\n");
  EXPECT_TRUE(demir::validate_plugins(config, loader).empty());
}

}  // namespace
