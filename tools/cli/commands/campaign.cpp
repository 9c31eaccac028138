// demir campaign [--runs N] [--seed S] [--jobs J] [--out DIR] [--worlds W,...] [--radios R,...] ...
// Generates random runs (missions, teams, worlds, radio conditions, failures, seeds) from one
// campaign seed, runs them in parallel, and checks each with the invariant checker and the
// achievability oracle (docs/reliability.md). Writes DIR/campaign.csv, DIR/summary.json and,
// for every run with a violation, DIR/failures/<run>/ with the config and mission that
// reproduce it. Exit status: 0 no violation, 1 violations, 2 bad input.
#include "command.hpp"
#include "parallel.hpp"
#include "progress_line.hpp"
#include "split_list.hpp"

#include <demir/campaign/checked_run.hpp>
#include <demir/campaign/generator.hpp>
#include <demir/campaign/report.hpp>
#include <demir/core/error.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace {

namespace fs = std::filesystem;

// What a failing run's folder says about itself, beside its files.
void write_violations(const demir::campaign::RunSpec& spec, const demir::campaign::RunOutcome& o, const fs::path& dir) {
  std::ofstream out(dir / "violations.txt");
  out << spec.id << " (" << spec.condition() << "): ended '" << o.reason << "' at t = " << o.end_time << " s, "
      << o.tasks_achieved << "/" << o.tasks_total << " tasks; the oracle says "
      << (o.oracle.achievable ? "achievable" : "unachievable") << "\n";
  for (const auto& v : o.violations) out << v << "\n";
  out << "reproduce: demir run config.yaml --out out --deterministic-summary\n";
}

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "campaign", "Run random missions, teams, worlds, radios and failures; check every run (docs/reliability.md)");
  auto runs = std::make_shared<std::size_t>(100);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto jobs = std::make_shared<int>(2);
  auto out = std::make_shared<std::string>("campaign");
  auto worlds = std::make_shared<std::string>("kinematic,abstract,box2d");
  auto radios = std::make_shared<std::string>("ideal,clean,loss,delay,range,mixed");
  auto opt = std::make_shared<demir::campaign::GeneratorOptions>();
  auto keep = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("--runs", *runs, "Runs to generate (default 100)");
  cmd->add_option("--seed", *seed, "Campaign seed: every run is drawn from it (default 1)");
  cmd->add_option("--jobs", *jobs, "Runs in parallel (default 2)");
  cmd->add_option("--out", *out, "Output folder (default: campaign)");
  cmd->add_option("--worlds", *worlds, "Comma-separated worlds to draw from (default kinematic,abstract,box2d)");
  cmd->add_option("--radios", *radios, "Comma-separated radio conditions (default ideal,clean,loss,delay,range,mixed)");
  cmd->add_option("--max-tasks", opt->max_tasks, "Most tasks in a mission (default 6)");
  cmd->add_option("--max-robots", opt->max_robots, "Most robots in a team (default 5)");
  cmd->add_option("--failure-share", opt->failure_share, "Share of runs in which robots crash (default 0.5)");
  cmd->add_option("--bound-factor", opt->bound_factor,
                  "Multiplies each run's time bound, for experiments (default 1; below 1 runs may miss it)");
  cmd->add_flag("--keep", *keep, "Keep every run's folder under DIR/runs, not only the failing ones");
  cmd->add_flag("-q,--quiet", *quiet, "No progress line");

  return [=]() -> int {
    if (*runs < 1 || *runs > 10'000'000) throw demir::InputError("--runs must be 1 to 10000000");
    if (*jobs < 1 || *jobs > 256) throw demir::InputError("--jobs must be 1 to 256");
    auto options = *opt;
    options.worlds = demir::cli::split_list(*worlds);
    options.radios = demir::cli::split_list(*radios);
    try {
      demir::campaign::check(options);
    } catch (const std::invalid_argument& e) {
      throw demir::InputError(e.what());
    }
    const fs::path dir = *out;
    fs::remove_all(dir / "runs");
    fs::remove_all(dir / "failures");
    fs::create_directories(dir);

    demir::campaign::Campaign c;
    c.seed = *seed;
    c.jobs = *jobs;
    for (std::size_t i = 0; i < *runs; ++i) c.specs.push_back(demir::campaign::generate(*seed, i, options));
    c.outcomes.resize(*runs);
    std::size_t done = 0, violating = 0;
    demir::cli::ProgressLine progress;
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    demir::cli::run_parallel(
        *runs, *jobs,
        [&](std::size_t i, demir::PluginLoader& loader) {
          const auto& spec = c.specs[i];
          const fs::path run_dir = dir / "runs" / spec.id;
          auto& o = c.outcomes[i] = demir::campaign::checked_run(spec, run_dir, loader);
          std::error_code ec;
          if (!o.ok()) {
            const fs::path keep_dir = dir / "failures" / spec.id;
            fs::create_directories(keep_dir.parent_path(), ec);
            fs::rename(run_dir, keep_dir, ec);
            if (!ec) write_violations(spec, o, keep_dir);
          } else if (!*keep) {
            fs::remove_all(run_dir, ec);
          }
        },
        [&](std::size_t i) {
          ++done;
          violating += c.outcomes[i].ok() ? 0 : 1;
          if (!*quiet)
            progress.show("campaign: " + std::to_string(done) + "/" + std::to_string(*runs) + " runs, " +
                              std::to_string(violating) + " with violations, " +
                              std::to_string(static_cast<long>(elapsed())) + " s",
                          done == *runs);
        });
    c.elapsed_s = elapsed();
    if (!*keep) fs::remove_all(dir / "runs");

    demir::campaign::write_csv(c, dir / "campaign.csv");
    std::ofstream summary(dir / "summary.json");
    summary << demir::campaign::summary(c).dump(2) << "\n";
    if (!summary) throw std::runtime_error("cannot write " + (dir / "summary.json").string());
    std::cout << *runs << " runs from campaign seed " << *seed << ", " << *jobs << " job(s), "
              << static_cast<long>(c.elapsed_s) << " s -> " << dir.string() << "\n"
              << demir::campaign::table(c);
    if (violating > 0)
      std::cout << violating << " run(s) with violations; each reproduces from " << (dir / "failures").string()
                << "/<run>/config.yaml\n";
    return violating == 0 ? demir::cli::kOk : demir::cli::kFailure;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("campaign", setup);
