#pragma once
// Subcommands register themselves here, one file each, so adding one touches nothing else.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace demir::cli {

// Exit statuses, the same for every subcommand.
inline constexpr int kOk = 0;
inline constexpr int kFailure = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kNotAchieved = 3;

// `setup` adds the subcommand to the app and returns the function to run when it is chosen.
using Setup = std::function<std::function<int()>(CLI::App& app)>;

struct Command {
  std::string name;
  Setup setup;
};

std::vector<Command>& commands();

struct Registrar {
  Registrar(std::string name, Setup setup) { commands().push_back({std::move(name), std::move(setup)}); }
};

}  // namespace demir::cli

#define DEMIR_CLI_COMMAND_CAT2(a, b) a##b
#define DEMIR_CLI_COMMAND_CAT(a, b) DEMIR_CLI_COMMAND_CAT2(a, b)
#define DEMIR_CLI_COMMAND(NAME, SETUP) \
  static const ::demir::cli::Registrar DEMIR_CLI_COMMAND_CAT(demir_cli_command_, __LINE__){NAME, SETUP}
