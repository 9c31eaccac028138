// demir import psplib FILE.sm [-o OUT.yaml] [--seed N] [--time-step S] [--time-limit S] [--selection P]
// Converts a benchmark instance into a run config (docs/psplib.md). Exit 2 on a malformed file.
#include "command.hpp"

#include <demir/psplib/conversion.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Convert a benchmark instance into a demir run config");
  cmd->require_subcommand(1);
  auto* psplib = cmd->add_subcommand("psplib", "PSPLIB single-mode RCPSP (.sm) -> run config with the mission inline");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto opt = std::make_shared<demir::psplib::ConversionOptions>();
  psplib->add_option("FILE", *file, "Instance, e.g. j301_1.sm")->required();
  psplib->add_option("-o,--out", *out, "Output YAML file (default: standard output)");
  psplib->add_option("--seed", opt->seed, "Seed written into the config (default 1)");
  psplib->add_option("--time-step", opt->time_step, "Simulation step, s (default 1: one period)");
  psplib->add_option("--time-limit", opt->time_limit, "Simulated time limit, s (default: 10 x the horizon)");
  psplib->add_option("--selection", opt->selection, "dptss | greedy | random (default dptss)");
  opt->traffic = "lean";
  psplib->add_option("--traffic", opt->traffic, "lean | legacy: the agents' status and announce rules (default lean)");

  return [=]() -> int {
    if (!(opt->time_step > 0)) throw demir::InputError("--time-step must be > 0 s");
    if (!(opt->time_limit >= 0)) throw demir::InputError("--time-limit must be >= 0 s");
    if (opt->selection != "dptss" && opt->selection != "greedy" && opt->selection != "random")
      throw demir::InputError("--selection '" + opt->selection + "': expected dptss, greedy or random");
    const auto instance = demir::psplib::parse_psplib_file(*file);
    const std::string yaml = demir::psplib::run_config_yaml(instance, *opt);
    if (out->empty()) {
      std::cout << yaml;
      return demir::cli::kOk;
    }
    std::ofstream o(*out);
    if (!(o << yaml)) throw std::runtime_error("cannot write " + *out);
    std::cerr << instance.name << ": " << instance.jobs.size() << " jobs (dummies included) -> " << *out << "\n";
    return demir::cli::kOk;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("import", setup);
