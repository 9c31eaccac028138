// One DPTSS decision against a plain Kahn topological sort of the same DAG (the baseline, same
// run), and one repair after a task completion against a full rebuild. Random layered DAGs with
// e ~ 2n, 50 robots of 4 capability types. Ratios: docs/performance.md, "Task selection".
#include <demir/selection/dptss_selector.hpp>
#include <demir/selection/selection_policy.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace {

using namespace demir;
using namespace demir::selection;

struct VectorCosts final : CostOracle {
  std::vector<double> c;
  double cost(int t) const override { return c[static_cast<std::size_t>(t)]; }
  double join_cost(int t) const override { return c[static_cast<std::size_t>(t)]; }
};

struct Bench {
  Mission mission;
  Team team;
  VectorCosts costs;
  BeliefSnapshot snapshot;
  std::vector<std::uint32_t> off, adj;  // successors, CSR, for the baseline
  std::size_t edges{0};
};

// Layers of ~sqrt(n) tasks; each task after the first layer has two distinct predecessors in the
// previous layer. Requirements drawn from six kinds over the capabilities a, b, c.
std::unique_ptr<Bench> make(int n) {
  auto b = std::make_unique<Bench>();
  std::mt19937_64 rng(42);
  const int width = std::max(2, static_cast<int>(std::sqrt(n)));
  const std::vector<std::pair<std::vector<std::string>, int>> kinds{
      {{"a"}, 1}, {{"b"}, 1}, {{"a", "b"}, 1}, {{"c"}, 2}, {{}, 1}, {{"a"}, 3}};
  for (int i = 0; i < n; ++i) {
    Task t;
    t.id = "t" + std::to_string(i);
    t.type = "work";
    const auto& k = kinds[rng() % kinds.size()];
    Slot s;
    s.capabilities = k.first;
    s.count = k.second;
    t.slots = {s};
    t.reqcs = static_cast<double>(rng() % 5);
    const int layer = i / width;
    if (layer > 0) {
      const int lo = (layer - 1) * width;
      const int a = lo + static_cast<int>(rng() % static_cast<unsigned>(width));
      int c = lo + static_cast<int>(rng() % static_cast<unsigned>(width));
      if (c == a) c = lo + (a - lo + 1) % width;
      t.deps = {"t" + std::to_string(a), "t" + std::to_string(c)};
    }
    b->mission.add(std::move(t));
    b->costs.c.push_back(static_cast<double>(rng() % 1000) / 10.0);
  }
  b->mission.index();
  const std::vector<std::vector<std::string>> types{{"a"}, {"b"}, {"a", "b"}, {"c"}};
  for (int r = 0; r < 50; ++r) {
    RobotSpec spec;
    spec.id = "r" + std::to_string(r);
    spec.capabilities = types[static_cast<std::size_t>(r % 4)];
    b->team.robots.push_back(spec);
  }
  b->snapshot = BeliefSnapshot::initial(b->mission, b->team, 2, b->costs);  // r2: {a, b}
  b->snapshot.curcs = 1000;
  const auto& succ = b->mission.successors();
  b->off.push_back(0);
  for (const auto& l : succ) {
    for (const int v : l) b->adj.push_back(static_cast<std::uint32_t>(v));
    b->off.push_back(static_cast<std::uint32_t>(b->adj.size()));
  }
  b->edges = b->adj.size();
  return b;
}

Bench& cached(int n) {
  static std::map<int, std::unique_ptr<Bench>> all;
  auto& b = all[n];
  if (!b) b = make(n);
  return *b;
}

void BM_KahnTopo(benchmark::State& state) {
  const Bench& b = cached(static_cast<int>(state.range(0)));
  const std::size_t n = b.off.size() - 1;
  std::vector<std::uint32_t> indeg(n), order(n);
  for (auto _ : state) {
    std::fill(indeg.begin(), indeg.end(), 0);
    for (const std::uint32_t v : b.adj) ++indeg[v];
    std::size_t head = 0, tail = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      if (indeg[i] == 0) order[tail++] = i;
    while (head < tail) {
      const std::uint32_t u = order[head++];
      for (std::uint32_t e = b.off[u]; e < b.off[u + 1]; ++e)
        if (--indeg[b.adj[e]] == 0) order[tail++] = b.adj[e];
    }
    benchmark::DoNotOptimize(order.data());
    benchmark::ClobberMemory();
  }
  state.counters["edges"] = static_cast<double>(b.edges);
}

// Full DPTSS from the snapshot: sets, L_C, Algorithms 2 and 3 (a rebuild, then decide()).
void BM_DptssDecision(benchmark::State& state) {
  const Bench& b = cached(static_cast<int>(state.range(0)));
  DptssSelector full;
  Decision d;
  for (auto _ : state) {
    full.rebuild(b.snapshot);
    d = full.decide(b.snapshot);
    benchmark::DoNotOptimize(d.task);
  }
  DptssSelector sel;
  sel.rebuild(b.snapshot);
  state.counters["belief_B_per_task"] =
      static_cast<double>(memory_bytes(b.snapshot) + sel.memory_bytes()) / static_cast<double>(b.mission.size());
  state.counters["active"] = static_cast<double>(d.active);
}

// The same, plus the whole rough schedule S_R materialised (Algorithm 1 in full).
void BM_DptssDecisionWithFullSchedule(benchmark::State& state) {
  const Bench& b = cached(static_cast<int>(state.range(0)));
  DptssSelector sel;
  for (auto _ : state) {
    sel.rebuild(b.snapshot);
    const Decision d = sel.decide(b.snapshot);
    const std::vector<int> sr = sel.rough_schedule(b.snapshot);
    benchmark::DoNotOptimize(d.task);
    benchmark::DoNotOptimize(sr.data());
  }
}

// One repair: the top active task is achieved (by another robot), on_task_achieved, decide.
// The next task to achieve is the head of the previous decision's S_R. The snapshot is restored
// and the selector rebuilt (untimed) when no active task is left.
void BM_RepairAfterCompletion(benchmark::State& state) {
  Bench& b = cached(static_cast<int>(state.range(0)));
  BeliefSnapshot s = b.snapshot;
  DptssSelector sel;
  sel.rebuild(s);
  Decision d = sel.decide(s);
  for (auto _ : state) {
    if (d.rough_schedule.empty()) {
      state.PauseTiming();
      s = b.snapshot;
      sel.rebuild(s);
      d = sel.decide(s);
      state.ResumeTiming();
    }
    const int t = d.rough_schedule.front();
    s.tasks[static_cast<std::size_t>(t)].precinfo.state = TaskState::achieved;
    sel.on_task_achieved(s, t);
    d = sel.decide(s);
    benchmark::DoNotOptimize(d.task);
  }
}

// One repair after a robot failure: classes recomputed, tasks whose class changed re-flagged.
// Robots other than self fail one by one; the team is restored (untimed) after 40.
void BM_RepairAfterRobotFailure(benchmark::State& state) {
  Bench& b = cached(static_cast<int>(state.range(0)));
  BeliefSnapshot s = b.snapshot;
  DptssSelector sel;
  sel.rebuild(s);
  int next = 0;
  for (auto _ : state) {
    if (next == 40) {
      state.PauseTiming();
      s = b.snapshot;
      sel.rebuild(s);
      next = 0;
      state.ResumeTiming();
    }
    const int r = next < s.self ? next : next + 1;
    ++next;
    s.robots[static_cast<std::size_t>(r)].alive = false;
    sel.on_robot_failed(s, r);
    const Decision d = sel.decide(s);
    benchmark::DoNotOptimize(d.task);
  }
}

// One repair after self moved: every active task's cost re-queried, T_A re-sorted.
void BM_RepairAfterCostsChanged(benchmark::State& state) {
  Bench& b = cached(static_cast<int>(state.range(0)));
  BeliefSnapshot s = b.snapshot;
  DptssSelector sel;
  sel.rebuild(s);
  for (auto _ : state) {
    sel.on_costs_changed(s);
    const Decision d = sel.decide(s);
    benchmark::DoNotOptimize(d.task);
  }
}

// The agents' call pattern: the snapshot is edited in place (here: the top active task is
// achieved by another robot), then the `dptss` policy decides. The policy finds the change by
// comparing the snapshot with its last one and repairs (docs/dptss.md). Baseline, same run:
// the same events with a rebuild per decision (what the policy did before).
template <bool Rebuild>
void policy_after_completion(benchmark::State& state) {
  Bench& b = cached(static_cast<int>(state.range(0)));
  BeliefSnapshot s = b.snapshot;
  auto policy = make_selection_policy("dptss", Params());
  DptssSelector full;
  const auto decide = [&] {
    if (!Rebuild) return policy->decide(s);
    full.rebuild(s);
    return full.decide(s);
  };
  Decision d = decide();
  for (auto _ : state) {
    if (d.rough_schedule.empty()) {
      state.PauseTiming();
      s = b.snapshot;
      d = decide();
      state.ResumeTiming();
    }
    s.tasks[static_cast<std::size_t>(d.rough_schedule.front())].precinfo.state = TaskState::achieved;
    d = decide();
    benchmark::DoNotOptimize(d.task);
  }
}
void BM_PolicyAfterCompletion(benchmark::State& state) { policy_after_completion<false>(state); }
void BM_RebuildAfterCompletion(benchmark::State& state) { policy_after_completion<true>(state); }

}  // namespace

BENCHMARK(BM_KahnTopo)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DptssDecision)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DptssDecisionWithFullSchedule)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RepairAfterCompletion)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RepairAfterRobotFailure)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RepairAfterCostsChanged)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RebuildAfterCompletion)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PolicyAfterCompletion)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
