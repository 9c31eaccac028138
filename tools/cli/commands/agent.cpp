// demir agent CONFIG --robot ID --connect EP [--timeout S]
// One robot's agent in its own process (docs/distributed.md): joins `demir world` at EP and
// answers its lockstep requests until Shutdown. Exit status: 0 after Shutdown, 2 bad input
// (unknown robot, refused by the world: config mismatch, robot already joined), 1 the world
// went silent for --timeout seconds.
#include "command.hpp"

#include <demir/config/run_config.hpp>
#include <demir/distributed/agent_client.hpp>
#include <demir/plugin/loader.hpp>

namespace {

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("agent", "Run one robot's agent, driven by `demir world`");
  auto config = std::make_shared<std::string>();
  auto opts = std::make_shared<demir::distributed::AgentClientOptions>();
  cmd->add_option("CONFIG", *config, "Run config (YAML), the same as the world's")->required();
  cmd->add_option("--robot", opts->robot, "Robot id of this agent")->required();
  cmd->add_option("--connect", opts->connect, "The world's endpoint, e.g. tcp://10.0.0.1:5555")->required();
  cmd->add_option("--timeout", opts->timeout, "Seconds without a word from the world before giving up (default 60)");
  auto key = std::make_shared<std::string>();
  cmd->add_option("--key", *key, "This robot's CURVE secret key file (default: from the config's distributed.curve)");

  return [=]() -> int {
    const auto cfg = demir::load_run_config(*config);
    if (!(opts->timeout > 0)) throw demir::InputError("--timeout must be > 0 seconds");
    opts->curve = demir::distributed::read_agent_curve(
        cfg.distributed, opts->robot, key->empty() ? std::nullopt : std::optional<std::filesystem::path>(*key));
    demir::PluginLoader loader;
    (void)demir::validate_plugins(cfg, loader);
    (void)demir::distributed::serve_agent(cfg, *opts, loader);
    return demir::cli::kOk;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("agent", setup);
