// demir keys generate DIR [--world] [--robots ID...] [--config CONFIG] [--force]
// CURVE key pairs for the distributed mode (docs/distributed.md, "Security").
// The command exists when the CLI links demir_zmq_security (tools/distributed/security/), whose
// include path then comes with it; a CLI built without it simply has no `keys`.
#if __has_include("security/key_files.hpp")
#include "command.hpp"

#include "security/key_files.hpp"

#include <demir/config/run_config.hpp>

#include <algorithm>
#include <iostream>

namespace {

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "CURVE key pairs for `demir world` and `demir agent`");
  cmd->require_subcommand(1);
  auto* gen = cmd->add_subcommand("generate", "Write DIR/<id>.key (secret, mode 0600) and DIR/<id>.pub per principal");
  auto dir = std::make_shared<std::string>();
  auto world = std::make_shared<bool>(false);
  auto robots = std::make_shared<std::vector<std::string>>();
  auto config = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  gen->add_option("DIR", *dir, "Folder for the key files (created, mode 0700, when missing)")->required();
  gen->add_flag("--world", *world, "A pair for the world (world.key, world.pub)");
  gen->add_option("--robots", *robots, "A pair for each of these robots");
  gen->add_option("--config", *config, "A pair for the world and for every robot of this run config's team");
  gen->add_flag("--force", *force, "Replace existing key files");

  return [=]() -> int {
    std::vector<std::string> ids;
    if (*world || !config->empty()) ids.push_back(demir::distributed::kWorldPrincipal);
    if (!config->empty())
      for (const auto& r : demir::load_run_config(*config).team.robots) ids.push_back(r.id);
    for (const auto& r : *robots)
      if (std::find(ids.begin(), ids.end(), r) == ids.end() || config->empty()) ids.push_back(r);
    if (std::count(ids.begin(), ids.end(), demir::distributed::kWorldPrincipal) > (*world || !config->empty() ? 1 : 0))
      throw demir::InputError("a robot named 'world' would share the world's key files; rename the robot");
    for (const auto& f : demir::distributed::generate_key_files(*dir, ids, *force)) std::cout << f.string() << "\n";
    return demir::cli::kOk;
  };
}

DEMIR_CLI_COMMAND("keys", setup);

}  // namespace

#endif  // __has_include("security/key_files.hpp")
