// Baseline: a seeded uniform pick among the active tasks that fit.
#include "policies.hpp"
#include "repairing_selector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace demir::selection::detail {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform pick among the fitting active tasks. The stream is a hash of the seed and of what
// the snapshot says (self, time, progress), so the same seed and beliefs give the same pick.
class RandomPolicy final : public SelectionPolicy {
 public:
  explicit RandomPolicy(const Params& p) {
    p.allow({"seed"});
    seed_ = static_cast<std::uint64_t>(p.integer("seed", 1));
  }
  Decision decide(const BeliefSnapshot& s) override {
    const auto& sel = selector_.sync(s);
    std::vector<int> pool;
    for (const int t : sel.active_tasks())
      if (fits_capacity(s, t) && std::isfinite(s.costs->cost(t))) pool.push_back(t);
    std::sort(pool.begin(), pool.end());
    int ts = -1;
    if (!pool.empty()) {
      std::uint64_t now_bits = 0;
      std::memcpy(&now_bits, &s.now, sizeof now_bits);
      std::uint64_t achieved = 0;
      for (const auto& t : s.tasks) achieved += t.state() == TaskState::achieved;
      std::uint64_t h = splitmix(seed_);
      for (const std::uint64_t v : {static_cast<std::uint64_t>(s.self), now_bits, achieved,
                                    static_cast<std::uint64_t>(static_cast<std::int64_t>(s.current_task()))})
        h = splitmix(h ^ v);
      ts = pool[static_cast<std::size_t>(h % pool.size())];
    }
    return baseline_decision(sel, s, ts);
  }
  const char* name() const override { return "random"; }

 private:
  std::uint64_t seed_{1};
  RepairingSelector selector_;  // the same sets as a rebuild per call, repaired
};

}  // namespace

std::unique_ptr<SelectionPolicy> make_random_policy(const Params& p) { return std::make_unique<RandomPolicy>(p); }

}  // namespace demir::selection::detail
