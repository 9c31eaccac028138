// demir run CONFIG [--seed N] [--out DIR] [--overwrite] [--quiet] [--fail ROBOT@TIME]... [--deterministic-summary]
// Failures: the config's `failures:` list plus every --fail.
// Exit status: 0 achieved, 3 not achieved (unachievable or time limit), 2 bad input.
#include "command.hpp"
#include "run_progress.hpp"
#include "seed_flag.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <iostream>
#include <sstream>

namespace {

std::string number_text(double x) {
  std::ostringstream ss;
  ss << x;
  return ss.str();
}

demir::sim::Failure parse_failure(const std::string& text, double time_limit) {
  const auto at = text.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == text.size())
    throw demir::InputError("--fail '" + text + "': expected ROBOT@TIME, e.g. r2@30");
  demir::sim::Failure f{text.substr(0, at), 0.0};
  try {
    std::size_t used = 0;
    f.at = std::stod(text.substr(at + 1), &used);
    if (used != text.size() - at - 1 || !(f.at >= 0)) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw demir::InputError("--fail '" + text + "': TIME must be a number of seconds >= 0");
  }
  // A failure after the end would silently never happen.
  if (f.at > time_limit)
    throw demir::InputError("--fail '" + text + "': TIME is past the config's time limit (" + number_text(time_limit) + " s)");
  return f;
}

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a mission in simulation and write events.jsonl, summary.json, trajectories.csv");
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out");
  auto seed = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto deterministic = std::make_shared<bool>(false);
  auto overwrite = std::make_shared<bool>(false);
  auto fails = std::make_shared<std::vector<std::string>>();
  auto traj = std::make_shared<double>(0.5);
  cmd->add_option("CONFIG", *config, "Run config (YAML)")->required();
  cmd->add_option("--seed", *seed, "Seed, overriding the config's");
  cmd->add_option("--out", *out, "Output folder (default: out)");
  cmd->add_flag("--overwrite", *overwrite, "Replace demir's output files in --out even if an earlier demir did not write them");
  cmd->add_flag("-q,--quiet", *quiet, "No progress line on stderr");
  cmd->add_flag("--deterministic-summary", *deterministic, "Leave wall-clock decision timings out of summary.json");
  cmd->add_option("--fail", *fails, "Inject a robot failure, ROBOT@TIME (seconds); repeatable, added to the config's failures:");
  cmd->add_option("--trajectory-period", *traj, "Seconds between trajectory rows (0: every step)");

  return [=]() -> int {
    auto cfg = demir::load_run_config(*config);
    if (const auto s = demir::cli::seed_flag(*seed)) cfg.seed = *s;
    demir::sim::RunOptions opt;
    opt.out_dir = *out;
    opt.overwrite = *overwrite;
    opt.deterministic_summary = *deterministic;
    opt.progress = demir::cli::run_progress(*quiet);
    if (!(*traj >= 0)) throw demir::InputError("--trajectory-period must be >= 0");
    opt.trajectory_period = *traj;
    // The config's `failures:` first, then each --fail: flags add to the list (a robot named
    // twice fails at the earlier time), so a scripted experiment can extend a shipped config.
    for (const auto& f : cfg.failures) opt.failures.push_back({f.robot, f.at});
    for (const auto& f : *fails) opt.failures.push_back(parse_failure(f, cfg.time_limit));
    demir::PluginLoader loader;
    (void)demir::validate_plugins(cfg, loader);  // every plugin refusal at once, with FILE:LINE:COL
    const auto r = demir::sim::run(cfg, opt, loader);
    if (!*quiet)
      std::cerr << (r.achieved ? "achieved" : "not achieved") << " (" << r.reason << ") at t = " << r.end_time << " s, "
                << r.tasks_achieved << "/" << r.tasks_total << " tasks, " << r.transport.sent << " messages -> "
                << *out << "\n";
    return r.achieved ? demir::cli::kOk : demir::cli::kNotAchieved;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("run", setup);
