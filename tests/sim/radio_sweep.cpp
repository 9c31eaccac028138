// demir_radio_sweep: the reliability sweep of docs/reliability.md. Runs each config (a run config
// YAML, or a PSPLIB .sm converted as `demir import psplib` does) under each radio condition for
// each seed, with the default agent settings, and checks every run's events with the invariant
// checker. Prints one markdown row per config and condition; every run not achieved or with a
// violation goes to stderr with its seed, so it can be run again with `demir run --seed`.
//
//   demir_radio_sweep [--seeds N] [--first-seed S] [--condition L,J,P,D[,R]]... [--plugins DIR] FILE...
//
// Conditions (latency s, jitter s, loss, duplication, and optionally the range as a fraction of
// the arena's diagonal) default to the four of the radio grid test.
// Exit 0 iff every run was achieved with no violation.
#include "support/checked_run.hpp"
#include "support/radio_conditions.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/psplib/conversion.hpp>
#include <demir/psplib/instance.hpp>
#include <demir/sim/runner.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace {

using namespace demir;

RunConfig load(const std::string& file) {
  if (file.size() > 3 && file.substr(file.size() - 3) == ".sm") {
    const auto inst = psplib::parse_psplib_file(file);
    const auto name = std::filesystem::path(file).stem().string() + ".yaml";
    return parse_run_config(Params(load_yaml_string(psplib::run_config_yaml(inst), name), name));
  }
  return load_run_config(file);
}

test::RadioConditions parse_condition(const std::string& text) {
  test::RadioConditions c;
  char comma = 0;
  std::istringstream in(text);
  bool ok = static_cast<bool>(in >> c.latency >> comma >> c.jitter >> comma >> c.loss >> comma >> c.duplicate);
  if (ok && !in.eof()) ok = (in >> comma >> c.range) && comma == ',' && c.range > 0 && in.eof();
  if (!ok || !in.eof()) {
    std::fprintf(stderr, "--condition '%s': expected LATENCY,JITTER,LOSS,DUP[,RANGE] (RANGE: a fraction of the arena's diagonal)\n",
                 text.c_str());
    std::exit(2);
  }
  return c;
}


constexpr const char* kUsage =
    "usage: demir_radio_sweep [--seeds N] [--first-seed S] [--condition L,J,P,D[,R]]... [--plugins DIR] FILE...\n";

// A number of the command line, or exit 2 saying which option it was for.
template <class T>
T number(const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const T v = std::is_same_v<T, int> ? static_cast<T>(std::stoi(text, &used)) : static_cast<T>(std::stoull(text, &used));
    if (used == text.size() && text.front() != '-') return v;
  } catch (const std::exception&) {
  }
  std::fprintf(stderr, "%s '%s': expected a whole number\n", option.c_str(), text.c_str());
  std::exit(2);
}

int sweep(int argc, char** argv);

}  // namespace

// Bad input (an unreadable file, a config the loader refuses) is reported, never thrown out.
int main(int argc, char** argv) {
  try {
    return sweep(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demir_radio_sweep: %s\n", e.what());
    return 2;
  }
}

namespace {

int sweep(int argc, char** argv) {
  int seeds = 20;
  std::uint64_t first_seed = 1;
  std::vector<test::RadioConditions> conditions;
  std::vector<std::string> files;
  std::vector<std::filesystem::path> plugin_dirs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (a == "--seeds") seeds = number<int>(a, value());
    else if (a == "--first-seed") first_seed = number<std::uint64_t>(a, value());
    else if (a == "--condition") conditions.push_back(parse_condition(value()));
    else if (a == "--plugins") plugin_dirs.emplace_back(value());
    else files.push_back(a);
  }
  if (conditions.empty()) conditions = {{0.05, 0, 0, 0}, {0.5, 0.5, 0, 0}, {0, 0, 0.3, 0}, {1.0, 0.5, 0.3, 0.1}};
  if (files.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  auto path = PluginLoader::default_search_path();
  path.insert(path.begin(), plugin_dirs.begin(), plugin_dirs.end());
  PluginLoader loader(path);
  const auto scratch = std::filesystem::temp_directory_path() / ("demir_radio_sweep_" + std::to_string(getpid()));
  bool clean = true;
  std::printf("| config | radio | runs | achieved | runs with violations | mean completion (s) |\n|---|---|---|---|---|---|\n");
  for (const auto& file : files) {
    const auto base = load(file);
    for (const auto& radio : conditions) {
      int achieved = 0, violated = 0;
      double completion = 0;
      for (int k = 0; k < seeds; ++k) {
        auto cfg = test::on_radio(base, radio);
        cfg.seed = first_seed + static_cast<std::uint64_t>(k);
        sim::RunOptions opt;
        opt.out_dir = scratch;
        opt.deterministic_summary = true;
        for (const auto& f : cfg.failures) opt.failures.push_back({f.robot, f.at});  // as `demir run` does
        std::filesystem::remove_all(scratch);
        const auto r = sim::run(cfg, opt, loader);
        const auto v = test::check_invariants((scratch / "events.jsonl").string(), cfg.mission, cfg.team,
                                              test::invariant_options(cfg, r.delivery_delay));
        achieved += r.achieved;
        violated += !v.empty();
        completion += r.completion_time;
        if (!r.achieved || !v.empty()) {
          clean = false;
          std::fprintf(stderr, "%s [%s] --seed %llu: %s, %zu of %zu tasks\n%s", file.c_str(), radio.label().c_str(),
                       static_cast<unsigned long long>(cfg.seed), r.reason.c_str(), r.tasks_achieved, r.tasks_total,
                       test::format_violations(v).c_str());
        }
      }
      std::printf("| %s | %s | %d | %d | %d | %.1f |\n", std::filesystem::path(file).filename().c_str(),
                  radio.label().c_str(), seeds, achieved, violated, completion / seeds);
      std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(scratch);
  return clean ? 0 : 1;
}

}  // namespace
