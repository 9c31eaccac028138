// demir validate FILE...: checks a run config or a mission file (and the plugins it names)
// without running it. Prints "FILE: ok (...)" or every error as FILE:LINE:COLUMN: message.
#include "command.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

#include <iostream>
#include <set>

namespace {

std::string summary(const demir::Mission& mission, std::size_t robots, const std::vector<std::string>& plugins,
                    const std::vector<std::string>& skipped) {
  std::string s = std::to_string(mission.size()) + (mission.size() == 1 ? " task, " : " tasks, ") +
                  std::to_string(robots) + (robots == 1 ? " robot" : " robots") + ", plugins:";
  for (const auto& p : plugins) s += " " + p;
  if (!skipped.empty()) {
    s += "; not checked:";
    for (const auto& p : skipped) s += " " + p;
  }
  return s;
}

std::vector<std::string> task_types(const demir::Mission& m) {
  std::set<std::string> types;
  for (const auto& t : m.tasks()) types.insert(t.type);
  return {types.begin(), types.end()};
}

// Throws the file's InputErrors (the caller prints them); returns the ok line.
std::string validate(const std::string& path, bool check_plugins) {
  const YAML::Node root = demir::load_yaml_file(path);
  const demir::Params params(root, path);
  demir::PluginLoader loader;
  const auto mode = check_plugins ? demir::MissingPlugin::error : demir::MissingPlugin::skip;
  if (demir::detect_input_kind(root) == demir::InputKind::run_config) {
    const demir::RunConfig config = demir::parse_run_config(params);
    std::vector<std::string> skipped;
    if (check_plugins) skipped = demir::validate_plugins(config, loader, mode);
    std::vector<std::string> plugins{"world=" + config.world.id, "transport=" + config.transport.id,
                                     "tie_break=" + config.tie_break.id};
    for (const auto& t : task_types(config.mission)) plugins.push_back("task_type=" + t);
    for (const auto& [type, choice] : config.cost_functions) plugins.push_back("cost_function[" + type + "]=" + choice.id);
    return summary(config.mission, config.team.robots.size(), plugins, skipped);
  }
  const demir::Mission mission = demir::parse_mission(params);
  std::vector<std::string> skipped;
  if (check_plugins) skipped = demir::validate_plugins(mission, loader, mode);
  std::vector<std::string> plugins;
  for (const auto& t : task_types(mission)) plugins.push_back("task_type=" + t);
  return summary(mission, 0, plugins, skipped);
}

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check run configs or mission files (and the plugins they name) without running them");
  auto files = std::make_shared<std::vector<std::string>>();
  auto no_plugins = std::make_shared<bool>(false);
  cmd->add_option("FILE", *files, "A run config (configs/*.yaml) or a mission (missions/*.yaml)")->required();
  cmd->add_flag("--no-plugins", *no_plugins, "Only check the files themselves, not the plugins they name");
  return [=]() -> int {
    int status = demir::cli::kOk;
    // Every file is checked, so one run reports everything; the status is the worst.
    for (const auto& path : *files) {
      try {
        const std::string ok = validate(path, !*no_plugins);
        std::cout << path << ": ok (" << ok << ")\n";
      } catch (const demir::InputErrors& e) {
        std::cerr << e.what() << "\n" << path << ": " << e.errors().size() << (e.errors().size() == 1 ? " error" : " errors") << "\n";
        status = demir::cli::kBadInput;
      } catch (const demir::InputError& e) {
        std::cerr << e.what() << "\n" << path << ": 1 error\n";
        status = demir::cli::kBadInput;
      }
    }
    return status;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("validate", setup);
