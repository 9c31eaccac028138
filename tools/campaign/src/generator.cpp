#include <demir/campaign/generator.hpp>
#include <demir/campaign/time_bound.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace demir::campaign {

namespace {

// SplitMix64: a few lines, the same numbers on every platform (the standard distributions are
// not specified bit for bit), and any (seed, index) pair starts its own stream.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  bool chance(double p) { return unit() < p; }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  // Uniform in [lo, hi], rounded to `decimals` so that the YAML written is the value used.
  double real(double lo, double hi, int decimals = 2) {
    const double scale = std::pow(10.0, decimals);
    return std::round((lo + unit() * (hi - lo)) * scale) / scale;
  }

 private:
  std::uint64_t state_;
};

const std::vector<std::string> kCapabilities{"camera", "gripper", "laser"};

std::vector<std::string> common_capabilities(const std::vector<SpecRobot>& robots, const std::vector<int>& group) {
  std::vector<std::string> out = robots[static_cast<std::size_t>(group.front())].capabilities;
  for (const int r : group) {
    const auto& caps = robots[static_cast<std::size_t>(r)].capabilities;
    std::erase_if(out, [&](const std::string& c) { return !std::binary_search(caps.begin(), caps.end(), c); });
  }
  return out;
}

// A slot the robots of `group` can fill together: a random part of what they all have.
SpecSlot slot_for(const std::vector<SpecRobot>& robots, const std::vector<int>& group, Rng& rng) {
  SpecSlot s;
  for (const auto& c : common_capabilities(robots, group))
    if (rng.chance(0.6)) s.capabilities.push_back(c);
  s.count = static_cast<int>(group.size());
  return s;
}

std::string weighted_pick(const std::vector<std::string>& names, Rng& rng) {
  std::vector<double> w;
  double total = 0;
  for (const auto& n : names) total += w.emplace_back(n == "box2d" ? 1.0 : 4.0);
  double x = rng.unit() * total;
  for (std::size_t i = 0; i < names.size(); ++i)
    if ((x -= w[i]) < 0) return names[i];
  return names.back();
}

SpecRadio draw_radio(const std::string& kind, double diagonal, Rng& rng) {
  SpecRadio r;
  r.kind = kind;
  const bool all = kind == "mixed";
  if (kind == "loss" || all) {
    r.loss = rng.real(0.02, 0.3);
    r.duplicate = rng.real(0.0, 0.1);
  }
  if (kind == "delay" || all) {
    r.latency = rng.real(0.01, 1.0);
    r.jitter = rng.real(0.0, 0.5);
  }
  if (kind == "range" || all) r.range = std::max(0.1, rng.real(0.3, 1.0) * diagonal);
  r.range = std::round(r.range * 100.0) / 100.0;
  return r;
}

std::string numbered(const char* prefix, std::size_t i, std::size_t n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%0*zu", prefix, n >= 10 ? 2 : 1, i);
  return buf;
}

// Longest chain of durations through the DAG (tasks are listed after their dependencies).
double critical_path(const std::vector<SpecTask>& tasks) {
  std::vector<double> finish(tasks.size(), 0.0);
  double longest = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    double start = 0;
    for (const auto& d : tasks[i].deps)
      for (std::size_t j = 0; j < i; ++j)
        if (tasks[j].id == d) start = std::max(start, finish[j]);
    finish[i] = start + tasks[i].duration;
    longest = std::max(longest, finish[i]);
  }
  return longest;
}

}  // namespace

void check(const GeneratorOptions& o) {
  const auto known = [](const std::vector<std::string>& got, const std::vector<std::string>& all, const char* what) {
    if (got.empty()) throw std::invalid_argument(std::string(what) + ": expected at least one");
    for (const auto& g : got)
      if (std::find(all.begin(), all.end(), g) == all.end()) {
        std::string list;
        for (const auto& a : all) list += (list.empty() ? "" : ", ") + a;
        throw std::invalid_argument(std::string(what) + ": unknown '" + g + "' (expected " + list + ")");
      }
  };
  known(o.worlds, kWorlds, "--worlds");
  known(o.radios, kRadios, "--radios");
  if (o.min_tasks < 1 || o.max_tasks < o.min_tasks || o.max_tasks > 50)
    throw std::invalid_argument("--tasks: expected 1 <= MIN <= MAX <= 50");
  if (o.min_robots < 1 || o.max_robots < o.min_robots || o.max_robots > 30)
    throw std::invalid_argument("--robots: expected 1 <= MIN <= MAX <= 30");
  if (!(o.failure_share >= 0 && o.failure_share <= 1)) throw std::invalid_argument("--failure-share: expected 0 to 1");
  if (!(o.bound_factor > 0 && std::isfinite(o.bound_factor))) throw std::invalid_argument("--bound-factor: expected > 0");
}

RunSpec generate(std::uint64_t campaign_seed, std::size_t index, const GeneratorOptions& o) {
  Rng head(campaign_seed);
  Rng rng(head.next() ^ (0xD1B54A32D192ED03ULL * (index + 1)));
  RunSpec s;
  s.index = index;
  s.campaign_seed = campaign_seed;
  s.id = "run" + std::to_string(index);
  s.seed = rng.next() >> 33;  // 31 bits: what a user types after --seed
  s.world = weighted_pick(o.worlds, rng);
  s.arena_x = rng.real(2.0, 5.0, 1);
  s.arena_y = rng.real(2.0, 5.0, 1);
  const double diagonal = std::hypot(s.arena_x, s.arena_y);

  // The team first: each robot has each capability with probability 1/2.
  const int m = rng.integer(o.min_robots, o.max_robots);
  for (int r = 0; r < m; ++r) {
    SpecRobot robot;
    robot.id = numbered("r", static_cast<std::size_t>(r + 1), static_cast<std::size_t>(m));
    for (const auto& c : kCapabilities)
      if (rng.chance(0.5)) robot.capabilities.push_back(c);
    if (rng.chance(0.4)) robot.capacity = rng.real(5.0, 30.0, 1);
    robot.max_speed = rng.real(0.15, 0.5);
    s.robots.push_back(std::move(robot));
  }

  // Then each task from a coalition the team has (so the whole team can staff every task): k
  // robots, in one slot of what they share or, for k >= 2, three times in ten, two slots of
  // what each half shares.
  const int n = rng.integer(o.min_tasks, o.max_tasks);
  for (int i = 0; i < n; ++i) {
    SpecTask t;
    t.id = numbered("t", static_cast<std::size_t>(i + 1), static_cast<std::size_t>(n));
    const int k = rng.integer(1, std::min(3, m));
    std::vector<int> order(static_cast<std::size_t>(m));
    for (int r = 0; r < m; ++r) order[static_cast<std::size_t>(r)] = r;
    for (int r = m - 1; r > 0; --r) std::swap(order[static_cast<std::size_t>(r)], order[static_cast<std::size_t>(rng.integer(0, r))]);
    const std::vector<int> group(order.begin(), order.begin() + k);
    if (k >= 2 && rng.chance(0.3)) {
      const auto half = group.begin() + rng.integer(1, k - 1);
      t.slots.push_back(slot_for(s.robots, {group.begin(), half}, rng));
      t.slots.push_back(slot_for(s.robots, {half, group.end()}, rng));
    } else {
      t.slots.push_back(slot_for(s.robots, group, rng));
    }
    if (rng.chance(0.3)) {
      double least = 10.0;
      for (const int r : group) least = std::min(least, s.robots[static_cast<std::size_t>(r)].capacity);
      if (least >= 1.0) t.reqcs = rng.real(1.0, least, 1);
    }
    int deps = 0;
    for (int j = 0; j < i && deps < 3; ++j)
      if (rng.chance(0.35)) t.deps.push_back(s.tasks[static_cast<std::size_t>(j)].id), ++deps;
    t.duration = rng.real(1.0, 8.0, 1);
    t.x = rng.real(0.25, s.arena_x - 0.25);
    t.y = rng.real(0.25, s.arena_y - 0.25);
    s.tasks.push_back(std::move(t));
  }

  // Capacity never binds: a robot's capacity covers every task it can afford at all (raised
  // to a fixed point, with a tenth to spare), so whether a task can be staffed depends only
  // on who is alive.
  for (auto& r : s.robots) {
    if (!std::isfinite(r.capacity)) continue;
    for (;;) {
      double sum = 0;
      for (const auto& t : s.tasks)
        if (t.reqcs <= r.capacity) sum += t.reqcs;
      if (sum + 0.05 <= r.capacity) break;
      r.capacity = std::ceil(sum * 10.0 + 1.0) / 10.0;  // a tenth to spare: sums of tenths are inexact
    }
  }

  s.radio = draw_radio(o.radios[static_cast<std::size_t>(rng.integer(0, static_cast<int>(o.radios.size()) - 1))],
                       diagonal, rng);

  // Crashes: one or two robots (never the whole team), during the time the mission needs.
  if (m >= 2 && rng.chance(o.failure_share)) {
    double slowest = 1e9;
    for (const auto& r : s.robots) slowest = std::min(slowest, r.max_speed);
    const double horizon = critical_path(s.tasks) + (s.spatial() ? diagonal / slowest : 0.0);
    const int f = rng.integer(1, std::min(2, m - 1));
    std::vector<std::size_t> victims;
    while (static_cast<int>(victims.size()) < f) {
      const auto v = static_cast<std::size_t>(rng.integer(0, m - 1));
      if (std::find(victims.begin(), victims.end(), v) == victims.end()) victims.push_back(v);
    }
    for (const auto v : victims) s.failures.push_back({s.robots[v].id, rng.real(0.0, horizon, 1)});
    std::sort(s.failures.begin(), s.failures.end(), [](const SpecFailure& a, const SpecFailure& b) { return a.at < b.at; });
  }

  s.time_limit = std::ceil(time_bound(s) * o.bound_factor * 10.0) / 10.0;
  s.time_limit = std::max(s.time_limit, s.time_step);
  return s;
}

std::string RunSpec::condition() const {
  return world + "/" + radio.kind + "/" + (failures.empty() ? "none" : "fail");
}

}  // namespace demir::campaign
