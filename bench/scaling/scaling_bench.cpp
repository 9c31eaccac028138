// How validation and a whole run scale with the mission's size: N independent `work` tasks for
// a team of 4 robots in the abstract world over the ideal transport, N = 1 000 (the baseline,
// measured in the same run), 3 000 and 10 000. Validation is what `demir validate` does (read
// the YAML file, parse, check every plugin); the run is `demir::sim::run` with no output folder.
// Figures: docs/performance.md, "Scaling with the mission's size".
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace demir;

// The run config of N tasks, written once per N into the temporary folder; returns its path.
std::string config_file(int n) {
  const auto dir = std::filesystem::temp_directory_path() / "demir_bench_scaling";
  std::filesystem::create_directories(dir);
  const auto path = dir / ("tasks_" + std::to_string(n) + ".yaml");
  if (std::filesystem::exists(path)) return path.string();
  std::ofstream f(path);
  f << "mission:\n  mission: {name: scaling}\n  tasks:\n";
  for (int i = 0; i < n; ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "    - {id: t%05d, type: work, reqcap: [c%d], relinfo: {duration: %d}}\n", i, i % 2,
                  1 + i % 3);
    f << line;
  }
  f << "team:\n";
  for (int r = 0; r < 4; ++r) f << "  - {id: r" << r << ", capabilities: [c0, c1]}\n";
  f << "world: abstract\ntransport: ideal\ntie_break: gpr\nselection: dptss\n"
       "seed: 1\ntime_step: 1\ntime_limit: 100000\n";
  return path.string();
}

void BM_Validate(benchmark::State& state) {
  const std::string path = config_file(static_cast<int>(state.range(0)));
  PluginLoader loader;
  for (auto _ : state) {
    const auto config = parse_run_config(Params(load_yaml_file(path), path));
    validate_plugins(config, loader, MissingPlugin::error);
    benchmark::DoNotOptimize(config.mission.size());
  }
  state.counters["tasks"] = static_cast<double>(state.range(0));
}

void BM_Run(benchmark::State& state) {
  const std::string path = config_file(static_cast<int>(state.range(0)));
  const auto config = parse_run_config(Params(load_yaml_file(path), path));
  PluginLoader loader;
  sim::RunResult r;
  for (auto _ : state) {
    r = sim::run(config, {}, loader);
    benchmark::DoNotOptimize(r.achieved);
  }
  if (!r.achieved) state.SkipWithError(("not achieved: " + r.reason).c_str());
  state.counters["tasks"] = static_cast<double>(state.range(0));
  state.counters["makespan_s"] = r.completion_time;
  state.counters["messages"] = static_cast<double>(r.transport.sent);
}

BENCHMARK(BM_Validate)->Arg(1000)->Arg(3000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Run)->Arg(1000)->Arg(3000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
