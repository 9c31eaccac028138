// demir bench psplib DIR [--jobs N] [--limit K] [--optimum FILE] [--policies P,...] [--csv FILE]
// Runs every PSPLIB instance of DIR through the simulation runner with each selection policy
// (dptss and, in the same run, the greedy baseline) and prints the makespans' deviation from the
// proven optima, and the wall time. docs/psplib.md explains the figures.
#include "command.hpp"
#include "parallel.hpp"
#include "progress_line.hpp"
#include "split_list.hpp"

#include <demir/config/run_config.hpp>
#include <demir/psplib/conversion.hpp>
#include <demir/psplib/optimum.hpp>
#include <demir/sim/runner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  std::string instance;
  std::string policy;
  int optimum{0};
  bool achieved{false};
  double makespan{0.0};  // s = periods
  double wall{0.0};      // s
  std::string error;
};

// Instances in PSPLIB order (parameter, instance), then by name for anything else.
std::vector<fs::path> instances(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw demir::InputError(dir.string() + ": not a directory");
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".sm" && !e.path().stem().string().ends_with("opt") &&
        !e.path().stem().string().ends_with("hrs"))
      out.push_back(e.path());
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) {
    const auto ka = demir::psplib::instance_key(a.string()), kb = demir::psplib::instance_key(b.string());
    if (ka.has_value() != kb.has_value()) return ka.has_value();  // PSPLIB names first
    if (ka && *ka != *kb) return *ka < *kb;
    return a.filename() < b.filename();
  });
  if (out.empty()) throw demir::InputError(dir.string() + ": no .sm instances");
  return out;
}

// `j30opt.sm` for a folder `j30`, in the folder itself or beside it; else the only *opt.sm there.
fs::path find_optimum(const fs::path& dir) {
  const fs::path d = fs::weakly_canonical(dir);
  const std::string set = d.filename().string();
  for (const fs::path& where : {d, d.parent_path()})
    for (const std::string& name : {set + "opt.sm", set + "hrs.sm"})
      if (fs::is_regular_file(where / name)) return where / name;
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.is_regular_file() && e.path().filename().string().ends_with("opt.sm")) found.push_back(e.path());
  if (found.size() == 1) return found[0];
  throw demir::InputError("no optimum file " + set + "opt.sm in " + d.string() + " or beside it; give --optimum FILE");
}

// K of the n instances, evenly spread so that every parameter group is represented.
std::vector<fs::path> spread(const std::vector<fs::path>& all, std::size_t k) {
  if (k == 0 || k >= all.size()) return all;
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back(all[i * all.size() / k]);
  return out;
}

// One instance, all policies: the conversion (psplib::run_config(), the config `demir import
// psplib` writes) is done once for them; only `selection` differs. Each run's wall time
// includes an equal share of the conversion.
std::vector<Outcome> run_instance(const fs::path& file, const std::vector<std::string>& policies,
                                  const demir::psplib::OptimumTable& optimum,
                                  demir::PluginLoader& loader, double time_step, std::uint64_t seed,
                                  const std::string& traffic) {
  std::vector<Outcome> out(policies.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].policy = policies[k];
    out[k].instance = file.stem().string();
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<demir::RunConfig> cfg;
  try {
    const auto inst = demir::psplib::parse_psplib_file(file.string());
    demir::psplib::ConversionOptions opt;
    opt.selection = policies.front();
    opt.time_step = time_step;
    opt.seed = seed;
    opt.traffic = traffic;
    cfg = demir::psplib::run_config(inst, opt);
    for (auto& o : out) o.instance = inst.name, o.optimum = optimum.makespan(inst.name).value_or(0);
  } catch (const std::exception& e) {
    for (auto& o : out) o.error = e.what();
  }
  const double share = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                       static_cast<double>(out.size());
  for (auto& o : out) {
    const auto t1 = std::chrono::steady_clock::now();
    if (cfg) try {
        cfg->selection = o.policy;
        demir::sim::RunOptions ro;
        ro.deterministic_summary = true;
        const auto r = demir::sim::run(*cfg, ro, loader);
        o.achieved = r.achieved;
        o.makespan = r.completion_time;
        if (!r.achieved) o.error = r.reason;
      } catch (const std::exception& e) {
        o.error = e.what();
      }
    o.wall = share + std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  return out;
}

std::function<int()> setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Benchmarks of allocation quality against known optima");
  cmd->require_subcommand(1);
  auto* psplib = cmd->add_subcommand("psplib", "Run every PSPLIB instance of DIR with dptss and the greedy baseline");
  auto dir = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(1);
  auto limit = std::make_shared<std::size_t>(0);
  auto optimum_file = std::make_shared<std::string>();
  auto policies = std::make_shared<std::string>("dptss,greedy");
  auto csv = std::make_shared<std::string>();
  auto time_step = std::make_shared<double>(1.0);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto max_robots = std::make_shared<int>(0);
  auto traffic = std::make_shared<std::string>("lean");
  psplib->add_option("DIR", *dir, "Folder of .sm instances, e.g. /work/shared/benchmarks/psplib/j30")->required();
  psplib->add_option("--jobs", *jobs, "Runs in parallel (default 1)");
  psplib->add_option("--limit", *limit, "Only K instances, evenly spread over the sorted set (default: all)");
  psplib->add_option("--optimum", *optimum_file, "Optimum table (default: <set>opt.sm in DIR or beside it)");
  psplib->add_option("--policies", *policies, "Comma-separated selection policies (default dptss,greedy)");
  psplib->add_option("--csv", *csv, "Also write one row per run: instance,policy,optimum,makespan,deviation,wall_s");
  psplib->add_option("--time-step", *time_step, "Simulation step, s (default 1: one period)");
  psplib->add_option("--seed", *seed, "Seed of every run (default 1)");
  psplib->add_option("--traffic", *traffic, "lean | legacy: the agents' status and announce rules (default lean)");
  psplib->add_option("--max-robots", *max_robots,
                     "Only instances whose team (sum of capacities) has at most N robots (default: all)");

  return [=]() -> int {
    if (*jobs < 1 || *jobs > 256) throw demir::InputError("--jobs must be 1 to 256");
    if (!(*time_step > 0)) throw demir::InputError("--time-step must be > 0 s");
    if (*traffic != "lean" && *traffic != "legacy") throw demir::InputError("--traffic: expected lean or legacy");
    const auto names = demir::cli::split_list(*policies);
    if (names.empty()) throw demir::InputError("--policies: expected at least one of dptss, greedy, random");
    for (const auto& p : names)
      if (p != "dptss" && p != "greedy" && p != "random")
        throw demir::InputError("--policies: unknown policy '" + p + "' (dptss, greedy, random)");
    // The agents' messages grow with the square of the team, so big teams are slow to simulate:
    // --max-robots keeps a benchmark short (and says how many instances it left out).
    std::vector<fs::path> eligible;
    std::size_t too_big = 0;
    for (const auto& f : instances(*dir)) {
      if (*max_robots > 0) {
        const auto inst = demir::psplib::parse_psplib_file(f.string());
        int robots = 0;
        for (const int c : inst.capacities) robots += c;
        if (robots > *max_robots) {
          ++too_big;
          continue;
        }
      }
      eligible.push_back(f);
    }
    if (eligible.empty()) throw demir::InputError("no instance of " + *dir + " has at most " + std::to_string(*max_robots) + " robots");
    const auto files = spread(eligible, *limit);
    const auto optimum = demir::psplib::OptimumTable::parse_file(optimum_file->empty() ? find_optimum(*dir).string() : *optimum_file);

    std::vector<Outcome> results(files.size() * names.size());  // instance-major, policies in order
    std::size_t done = 0;
    demir::cli::ProgressLine progress;
    const auto t0 = std::chrono::steady_clock::now();
    demir::cli::run_parallel(
        files.size(), *jobs,
        [&](std::size_t i, demir::PluginLoader& loader) {
          auto got = run_instance(files[i], names, optimum, loader, *time_step, *seed, *traffic);
          std::move(got.begin(), got.end(), results.begin() + static_cast<std::ptrdiff_t>(i * names.size()));
        },
        [&](std::size_t) {
          done += names.size();
          progress.show(std::to_string(done) + "/" + std::to_string(results.size()) + " runs", done == results.size());
        });
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (!csv->empty()) {
      std::ofstream out(*csv);
      out << "instance,policy,optimum,achieved,makespan,deviation,wall_s\n";
      for (const auto& r : results)
        out << r.instance << "," << r.policy << "," << r.optimum << "," << (r.achieved ? 1 : 0) << "," << r.makespan
            << "," << (r.optimum > 0 && r.achieved ? (r.makespan - r.optimum) / r.optimum : NAN) << "," << r.wall << "\n";
      if (!out) throw std::runtime_error("cannot write " + *csv);
    }

    bool all_ok = true;
    if (too_big > 0) std::cout << too_big << " instances with more than " << *max_robots << " robots left out\n";
    std::cout << files.size() << " instances from " << *dir << ", " << *jobs << " job(s), time step " << *time_step
              << " s, seed " << *seed << ", traffic " << *traffic << "\n"
              << std::left << std::setw(8) << "policy" << std::right << std::setw(9) << "achieved" << std::setw(14)
              << "mean dev %" << std::setw(12) << "max dev %" << std::setw(10) << "worst" << std::setw(15)
              << "mean makespan" << std::setw(12) << "wall s" << "\n";
    std::map<std::string, double> mean_makespan;
    for (const auto& p : names) {
      double sum_dev = 0, max_dev = -1, sum_ms = 0, wall = 0;
      std::size_t ok = 0, n = 0;
      std::string worst = "-";
      for (const auto& r : results) {
        if (r.policy != p) continue;
        ++n;
        wall += r.wall;
        if (!r.achieved || r.optimum <= 0) {
          all_ok = false;
          std::cerr << r.instance << " (" << p << "): " << (r.error.empty() ? "no optimum in the table" : r.error) << "\n";
          continue;
        }
        ++ok;
        const double dev = 100.0 * (r.makespan - r.optimum) / r.optimum;
        sum_dev += dev;
        sum_ms += r.makespan;
        if (dev > max_dev) {
          max_dev = dev;
          worst = r.instance;
        }
      }
      const double k = ok ? static_cast<double>(ok) : NAN;
      mean_makespan[p] = sum_ms / k;
      std::cout << std::left << std::setw(8) << p << std::right << std::setw(5) << ok << "/" << std::setw(3) << std::left
                << n << std::right << std::fixed << std::setprecision(2) << std::setw(14) << sum_dev / k << std::setw(12)
                << (ok ? max_dev : NAN) << std::setw(10) << worst << std::setw(15) << mean_makespan[p] << std::setw(12)
                << wall << "\n";
    }
    if (mean_makespan.count("dptss") && mean_makespan.count("greedy"))
      std::cout << "mean makespan dptss / greedy: " << std::setprecision(4)
                << mean_makespan["dptss"] / mean_makespan["greedy"] << "\n";
    std::cout << "elapsed " << std::setprecision(1) << elapsed << " s\n";
    return all_ok ? demir::cli::kOk : demir::cli::kNotAchieved;
  };
}

}  // namespace

DEMIR_CLI_COMMAND("bench", setup);
