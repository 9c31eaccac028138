// demir — the command line. Exit status: 0 success, 2 bad input, 1 other failure
// (and 3 from `demir run` when the mission was not achieved).
#include "allocator.hpp"
#include "command.hpp"

#include <demir/core/error.hpp>
#include <demir/version.hpp>

#include <algorithm>
#include <iostream>
#include <map>

namespace demir::cli {
std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}
}  // namespace demir::cli

int main(int argc, char** argv) {
  using namespace demir::cli;
  CLI::App app{"demir — distributed multi-robot task allocation for interrelated, resource-constrained tasks"};
  app.set_version_flag("--version", std::string(DEMIR_VERSION_STRING) + " (allocator: " + allocator() + ")");
  app.require_subcommand(1);
  auto& cmds = commands();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::map<std::string, std::function<int()>> run;
  for (auto& c : cmds) run[c.name] = c.setup(app);
  if (argc > 1 && argv[1][0] != '-' && !run.contains(argv[1])) {
    std::vector<std::string> names;
    for (const auto& c : cmds) names.push_back(c.name);
    std::string msg = std::string("demir: unknown command '") + argv[1] + "'";
    const std::string near = demir::nearest(argv[1], names);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    std::cerr << msg << "\nRun demir --help for the list of commands.\n";
    return kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    for (auto* sub : app.get_subcommands()) return run.at(sub->get_name())();
  } catch (const demir::InputErrors& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const demir::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const demir::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kFailure;
  }
  return kFailure;
}
