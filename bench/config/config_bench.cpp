// What safety and validation cost when reading a mission, against plain YAML::Load of the same
// text in the same run (the baseline: what reading would cost with no checks at all).
// Missions of n `work` tasks in a chain of layers, each with reqcap, deps and relinfo.
#include <demir/config/run_config.hpp>

#include <benchmark/benchmark.h>

#include <sstream>

namespace {

std::string mission_text(int n) {
  std::ostringstream y;
  y << "mission: {name: bench}\narena: {size: [50, 50]}\ntasks:\n";
  for (int i = 0; i < n; ++i) {
    y << "  - id: t" << i << "\n    type: work\n    reqcap: [" << (i % 2 ? "camera" : "gripper") << "]\n    reqno: "
      << 1 + i % 3 << "\n";
    if (i >= 10) y << "    deps: [t" << i - 10 << ", t" << i - 1 - (i % 7) << "]\n";
    y << "    relinfo: {duration: " << 5 + i % 11 << ", location: [" << (i % 50) << ", " << (i / 50) % 50 << "]}\n";
  }
  return y.str();
}

std::string laughs(int levels) {
  std::ostringstream y;
  y << "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int l = 1; l < levels; ++l) {
    const char c = static_cast<char>('a' + l), p = static_cast<char>('a' + l - 1);
    y << c << ": &" << c << " [";
    for (int i = 0; i < 10; ++i) y << (i ? ", " : "") << "*" << p;
    y << "]\n";
  }
  return y.str();
}

void BM_PlainYamlLoad(benchmark::State& state) {
  const std::string text = mission_text(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(YAML::Load(text));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_GuardedYamlLoad(benchmark::State& state) {
  const std::string text = mission_text(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(demir::load_yaml_string(text, "bench.yaml"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_ParseMission(benchmark::State& state) {
  const std::string text = mission_text(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const demir::Params root(demir::load_yaml_string(text, "bench.yaml"), "bench.yaml");
    benchmark::DoNotOptimize(demir::parse_mission(root));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

// Refusing a 9-level billion laughs (10^9 nodes expanded) against yaml-cpp merely loading it.
void BM_PlainLoadLaughs(benchmark::State& state) {
  const std::string text = laughs(9);
  for (auto _ : state) benchmark::DoNotOptimize(YAML::Load(text));
}

void BM_RefuseLaughs(benchmark::State& state) {
  const std::string text = laughs(9);
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(demir::load_yaml_string(text, "laughs.yaml"));
      state.SkipWithError("billion laughs accepted");
      break;
    } catch (const demir::InputError&) {
    }
  }
}

}  // namespace

BENCHMARK(BM_PlainYamlLoad)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GuardedYamlLoad)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ParseMission)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlainLoadLaughs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RefuseLaughs)->Unit(benchmark::kMicrosecond);
