// Allocation end to end on PSPLIB j30 instances: a whole distributed demir run (one agent per
// robot, Contract-Net over the ideal transport, DPTSS, abstract world) against the baseline of
// a centralised serial schedule-generation scheme (SGS: jobs in topological order, each at its
// earliest precedence- and resource-feasible period) on the same instance, in the same run.
// Counters: makespan (simulated s = periods), and for demir messages and agent-steps per second.
// Figures: docs/performance.md, "Allocation end to end".
#include <demir/config/run_config.hpp>
#include <demir/psplib/conversion.hpp>
#include <demir/sim/runner.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace demir;

// j3048_10 (162 robots, coalitions of 20+) is left out: a run takes minutes (see the section's
// known limits in docs/performance.md).
const char* const kInstances[] = {"j301_1"};

const psplib::Instance& instance(std::size_t i) {
  static std::map<std::size_t, psplib::Instance> cache;
  auto it = cache.find(i);
  if (it == cache.end())
    it = cache.emplace(i, psplib::parse_psplib_file(std::string(DEMIR_SOURCE_DIR "/tests/psplib/data/") +
                                                    kInstances[i] + ".sm")).first;
  return it->second;
}

// Serial SGS: the classic RCPSP list scheduler, with resource profiles per period.
int serial_sgs(const psplib::Instance& in) {
  const std::size_t n = in.jobs.size(), k = in.resources();
  std::vector<std::vector<int>> preds(n);
  for (const auto& j : in.jobs)
    for (int s : j.successors) preds[static_cast<std::size_t>(s - 1)].push_back(j.number - 1);
  int horizon = 0;
  for (const auto& j : in.jobs) horizon += j.duration;
  std::vector<std::vector<int>> used(static_cast<std::size_t>(horizon) + 1, std::vector<int>(k, 0));
  std::vector<int> finish(n, -1);
  std::vector<bool> done(n, false);
  for (std::size_t scheduled = 0; scheduled < n; ++scheduled) {
    std::size_t pick = n;  // lowest-numbered job whose predecessors are all scheduled
    for (std::size_t j = 0; j < n && pick == n; ++j)
      if (!done[j] && std::all_of(preds[j].begin(), preds[j].end(), [&](int p) { return done[static_cast<std::size_t>(p)]; }))
        pick = j;
    const auto& job = in.jobs[pick];
    int t = 0;
    for (int p : preds[pick]) t = std::max(t, finish[static_cast<std::size_t>(p)]);
    auto fits = [&](int s) {
      for (int u = s; u < s + job.duration; ++u)
        for (std::size_t r = 0; r < k; ++r)
          if (used[static_cast<std::size_t>(u)][r] + job.requests[r] > in.capacities[r]) return false;
      return true;
    };
    while (!fits(t)) ++t;
    for (int u = t; u < t + job.duration; ++u)
      for (std::size_t r = 0; r < k; ++r) used[static_cast<std::size_t>(u)][r] += job.requests[r];
    finish[pick] = t + job.duration;
    done[pick] = true;
  }
  return *std::max_element(finish.begin(), finish.end());
}

void BM_SerialSgs(benchmark::State& state) {
  const auto& in = instance(static_cast<std::size_t>(state.range(0)));
  int makespan = 0;
  for (auto _ : state) {
    makespan = serial_sgs(in);
    benchmark::DoNotOptimize(makespan);
  }
  state.SetLabel(in.name);
  state.counters["makespan"] = makespan;
}

void BM_DemirRun(benchmark::State& state) {
  const auto& in = instance(static_cast<std::size_t>(state.range(0)));
  psplib::ConversionOptions opt;
  opt.traffic = state.range(1) ? "lean" : "legacy";  // the agents' traffic rules (docs/psplib.md)
  const auto yaml = psplib::run_config_yaml(in, opt);
  const auto cfg = parse_run_config(Params(load_yaml_string(yaml, in.name + ".yaml"), in.name + ".yaml"));
  PluginLoader loader;
  sim::RunResult r;
  for (auto _ : state) {
    r = sim::run(cfg, {}, loader);
    benchmark::DoNotOptimize(r.achieved);
  }
  if (!r.achieved) state.SkipWithError(("not achieved: " + r.reason).c_str());
  state.SetLabel(in.name);
  state.counters["makespan"] = r.completion_time;
  state.counters["messages"] = static_cast<double>(r.transport.sent);
  const double agent_steps = (r.end_time / cfg.time_step + 1) * static_cast<double>(cfg.team.robots.size());
  state.counters["agent_steps/s"] = benchmark::Counter(agent_steps, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_SerialSgs)->DenseRange(0, 0)->Unit(benchmark::kMicrosecond);
// range(1): 0 = legacy traffic (a Status every heartbeat), 1 = lean (delta statuses, deferred announces).
BENCHMARK(BM_DemirRun)->ArgsProduct({{0}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
