// DPTSS for one robot: the sets of Sec. IV-B kept as per-task flags plus two sorted lists (the
// active part of S_R and L_C), so that one event touches only the tasks it concerns.
#include "mission_graph.hpp"
#include "requirement_classes.hpp"

#include <demir/selection/dptss_selector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace demir::selection {

using detail::ClassInfo;
using detail::MissionGraph;
using detail::RequirementClasses;

namespace {

enum : std::uint8_t {
  kAchieved = 1,
  kSuitable = 2,
  kExecutable = 4,
  kEligible = 8,
  kActive = 16,
  kCritical = 32,
  kJoinable = 64,
};

using Keyed = std::pair<double, int>;

void insert_sorted(std::vector<Keyed>& v, Keyed k) { v.insert(std::lower_bound(v.begin(), v.end(), k), k); }
void erase_sorted(std::vector<Keyed>& v, Keyed k) {
  const auto it = std::lower_bound(v.begin(), v.end(), k);
  if (it != v.end() && *it == k) v.erase(it);
}

std::string choice(const Params& p, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed) {
  const std::string v = p.string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    std::string msg = "'" + v + "' is not one of: " + list;
    if (const std::string near = nearest(v, allowed); !near.empty()) msg += "; did you mean '" + near + "'?";
    p.fail(key, msg);
  }
  return v;
}

}  // namespace

DptssOptions DptssOptions::from(const Params& p) {
  p.allow({"critical_threshold", "select_from", "join_when", "schedule_preview"});
  DptssOptions o;
  o.critical_threshold = p.number("critical_threshold", 0.5);
  o.select_from = choice(p, "select_from", "top", {"top", "first_fitting"}) == "top" ? SelectFrom::top
                                                                                  : SelectFrom::first_fitting;
  o.join_when = choice(p, "join_when", "understaffed", {"understaffed", "cheaper"}) == "understaffed"
                    ? JoinWhen::understaffed
                    : JoinWhen::cheaper;
  const long preview = p.integer("schedule_preview", 8);
  if (preview < 0) p.fail("schedule_preview", "must be >= 0 (0: the whole schedule)");
  o.schedule_preview = static_cast<std::size_t>(preview);
  return o;
}

struct DptssSelector::State {
  std::shared_ptr<const MissionGraph> g;
  RequirementClasses classes;
  int current{-1};
  std::vector<std::uint32_t> cls;
  std::vector<std::int32_t> unmet;  // direct predecessors not achieved
  // Achieved-ness as counted in the successors' `unmet`. Not the kAchieved flag: refreshing a
  // successor sets its flag, and its own successors must still be told (several tasks achieved
  // between two decisions, a predecessor and its successor among them: j301_7 stalled so).
  std::vector<char> counted;
  std::vector<int> work;
  std::vector<std::uint8_t> flags;
  std::vector<double> cost_key;     // key of the task in `actives` (valid while active)
  std::vector<double> pct_key;      // -P_ct, key of the task in `crit` (valid while critical)
  std::vector<Keyed> actives;       // (cost, index): the active part of S_R, in order
  std::vector<Keyed> crit;          // (-P_ct, index): L_C, most critical first
  std::vector<int> joinable;        // ascending
  std::size_t n_eligible{0};
  bool ready{false};

  double cost_of(const BeliefSnapshot& s, int i) const {
    const double c = s.costs->cost(i);
    if (std::isnan(c) || c < 0)
      throw InputError("cost oracle: cost " + std::to_string(c) + " for task '" +
                       g->mission->tasks()[static_cast<std::size_t>(i)].id + "' (must be >= 0 or +inf)");
    return c;
  }

  std::uint8_t compute_flags(const BeliefSnapshot& s, int i, double threshold) {
    const auto u = static_cast<std::size_t>(i);
    const TaskBelief& b = s.tasks[u];
    cls[u] = classes.class_of(*g, static_cast<std::uint32_t>(i), b.reqno);
    const ClassInfo& info = classes.info(cls[u]);
    // Self's own task is in execution by self; it stays eligible for self (docs/dptss.md).
    const bool achieved = b.state() == TaskState::achieved;
    const bool others = b.state() == TaskState::in_execution && i != current;
    std::uint8_t f = 0;
    if (achieved) f |= kAchieved;
    if (info.suitable) f |= kSuitable;
    if (info.executable) f |= kExecutable;
    if (!achieved && !others && info.suitable && info.executable) {
      f |= kEligible;
      if (unmet[u] == 0) f |= kActive;
      if (info.pct >= threshold) f |= kCritical;
    }
    if (others && info.suitable && unmet[u] == 0) f |= kJoinable;
    return f;
  }

  // Brings task i's flags and list memberships up to date with `s`.
  void refresh(const BeliefSnapshot& s, int i, double threshold) {
    const auto u = static_cast<std::size_t>(i);
    const std::uint8_t old = flags[u];
    const std::uint8_t now = compute_flags(s, i, threshold);
    flags[u] = now;
    if ((old & kEligible) != (now & kEligible)) {
      if (now & kEligible) ++n_eligible; else --n_eligible;
    }
    if ((old & kActive) && !(now & kActive)) erase_sorted(actives, {cost_key[u], i});
    if (!(old & kActive) && (now & kActive)) {
      cost_key[u] = cost_of(s, i);
      insert_sorted(actives, {cost_key[u], i});
    }
    const double pct = -classes.info(cls[u]).pct;
    if ((old & kCritical) && (!(now & kCritical) || pct != pct_key[u])) erase_sorted(crit, {pct_key[u], i});
    if ((now & kCritical) && (!(old & kCritical) || pct != pct_key[u])) {
      pct_key[u] = pct;
      insert_sorted(crit, {pct, i});
    }
    if ((old & kJoinable) != (now & kJoinable)) {
      const auto it = std::lower_bound(joinable.begin(), joinable.end(), i);
      if (now & kJoinable) joinable.insert(it, i); else joinable.erase(it);
    }
  }

  // Estimated completion time of every task, from `s.now` (Algorithm 1's ordering key).
  std::vector<double> completion_times(const BeliefSnapshot& s) const {
    std::vector<double> ect(g->n, 0.0);
    for (const std::uint32_t i : g->topo) {
      if (flags[i] & kAchieved) continue;
      double start = 0.0;
      for (std::uint32_t e = g->pred_off[i]; e < g->pred_off[i + 1]; ++e) start = std::max(start, ect[g->preds[e]]);
      const PrecInfo& pi = s.tasks[i].precinfo;
      if (flags[i] & kEligible)
        ect[i] = start + cost_of(s, static_cast<int>(i));
      else if (pi.state == TaskState::in_execution && std::isfinite(pi.estimated_achievement_time))
        ect[i] = std::max(start, pi.estimated_achievement_time - s.now);
      else
        ect[i] = start;  // someone else's task, duration unknown to self
    }
    return ect;
  }

  // The inactive part of S_R: T_I by (completion time, topological rank), first `limit` only.
  std::vector<int> inactive_part(const BeliefSnapshot& s, std::size_t limit) const {
    const std::vector<double> ect = completion_times(s);
    struct Item { double t; std::uint32_t rank; int i; };
    std::vector<Item> items;
    for (std::uint32_t i = 0; i < g->n; ++i)
      if ((flags[i] & kEligible) && !(flags[i] & kActive)) items.push_back({ect[i], g->rank[i], static_cast<int>(i)});
    const auto less = [](const Item& a, const Item& b) { return a.t != b.t ? a.t < b.t : a.rank < b.rank; };
    limit = std::min(limit, items.size());
    std::partial_sort(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(limit), items.end(), less);
    std::vector<int> out;
    out.reserve(limit);
    for (std::size_t k = 0; k < limit; ++k) out.push_back(items[k].i);
    return out;
  }
};

DptssSelector::DptssSelector(DptssOptions options) : options_(options) {}
DptssSelector::~DptssSelector() = default;
DptssSelector::DptssSelector(DptssSelector&&) noexcept = default;
DptssSelector& DptssSelector::operator=(DptssSelector&&) noexcept = default;

void DptssSelector::rebuild(const BeliefSnapshot& s) {
  s.validate();
  rebuild_sets(s);
}

void DptssSelector::rebuild_sets(const BeliefSnapshot& s) {
  // The mission's static graph and the team's classes are kept between rebuilds (a mission is
  // not edited while a selector uses it); everything that depends on the beliefs is redone.
  if (!state_ || !state_->g->describes(*s.mission)) {
    auto fresh = std::make_unique<State>();
    fresh->g = MissionGraph::build(*s.mission);
    state_ = std::move(fresh);
  }
  State& st = *state_;
  st.ready = false;  // until the end: a throwing cost oracle leaves no half-built state in use
  const MissionGraph& g = *st.g;
  st.classes.set_team(g, s);
  st.current = s.current_task();
  st.cls.assign(g.n, 0);
  st.unmet.assign(g.n, 0);
  st.counted.assign(g.n, 0);
  st.flags.assign(g.n, 0);
  st.cost_key.assign(g.n, 0.0);
  st.pct_key.assign(g.n, 0.0);
  st.actives.clear();
  st.crit.clear();
  st.joinable.clear();
  st.n_eligible = 0;
  for (std::uint32_t i = 0; i < g.n; ++i) {
    std::int32_t u = 0;
    for (std::uint32_t e = g.pred_off[i]; e < g.pred_off[i + 1]; ++e)
      u += s.tasks[g.preds[e]].state() != TaskState::achieved;
    st.unmet[i] = u;
    st.counted[i] = s.tasks[i].state() == TaskState::achieved;
    const int t = static_cast<int>(i);
    const std::uint8_t f = st.compute_flags(s, t, options_.critical_threshold);
    st.flags[i] = f;
    if (f & kEligible) ++st.n_eligible;
    if (f & kActive) st.actives.emplace_back(st.cost_key[i] = st.cost_of(s, t), t);
    if (f & kCritical) st.crit.emplace_back(st.pct_key[i] = -st.classes.info(st.cls[i]).pct, t);
    if (f & kJoinable) st.joinable.push_back(t);
  }
  std::sort(st.actives.begin(), st.actives.end());
  std::sort(st.crit.begin(), st.crit.end());
  st.ready = true;
}

void DptssSelector::on_task_changed(const BeliefSnapshot& s, int task) {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: on_task_changed before rebuild");
  if (s.mission == nullptr || !state_->g->describes(*s.mission) || s.tasks.size() != state_->g->n)
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  if (task < 0 || static_cast<std::size_t>(task) >= s.tasks.size())
    throw InputError("DptssSelector: task index " + std::to_string(task) + " out of range");
  if (s.self < 0 || static_cast<std::size_t>(s.self) >= s.robots.size())
    throw InputError("DptssSelector: self index out of range");
  State& st = *state_;
  const MissionGraph& g = *st.g;
  const double thr = options_.critical_threshold;
  // Refreshes one task; when its achieved-ness changed, its successors' counts and theirs in
  // turn (each task's count flips at most once a call).
  const auto update = [&](int first) {
    st.work.assign(1, first);
    while (!st.work.empty()) {
      const int i = st.work.back();
      st.work.pop_back();
      const auto u = static_cast<std::size_t>(i);
      st.refresh(s, i, thr);
      const bool is = st.flags[u] & kAchieved;
      if (static_cast<bool>(st.counted[u]) == is) continue;
      st.counted[u] = is;
      for (std::uint32_t e = g.succ_off[u]; e < g.succ_off[u + 1]; ++e) {
        const std::uint32_t v = g.succs[e];
        st.unmet[v] += is ? -1 : 1;
        st.work.push_back(static_cast<int>(v));
      }
    }
  };
  // Self's own commitment changes which task counts as "in execution by others".
  const int cur = s.current_task();
  if (cur != st.current) {
    const int old = st.current;
    st.current = cur;
    if (old >= 0) update(old);
    if (cur >= 0) update(cur);
  }
  update(task);
}

void DptssSelector::on_task_achieved(const BeliefSnapshot& s, int task) { on_task_changed(s, task); }
void DptssSelector::on_reqno_changed(const BeliefSnapshot& s, int task) {
  if (task >= 0 && static_cast<std::size_t>(task) < s.tasks.size() && s.tasks[static_cast<std::size_t>(task)].reqno < 0)
    throw InputError("DptssSelector: reqno must be >= 0");
  on_task_changed(s, task);
}

void DptssSelector::retag_team(const BeliefSnapshot& s) {
  State& st = *state_;
  const std::vector<char> changed = st.classes.set_team(*st.g, s);
  std::size_t touched = 0;
  for (std::uint32_t i = 0; i < st.g->n; ++i) touched += changed[st.cls[i]] != 0;
  // A team change usually moves P_ct for whole classes; past a few tasks, one-by-one sorted
  // inserts cost more than rebuilding, which gives the same result by definition.
  if (touched > st.g->n / 8 + 16) {
    rebuild_sets(s);  // the classes are already up to date: set_team in it changes nothing
    return;
  }
  for (std::uint32_t i = 0; i < st.g->n; ++i)
    if (changed[st.cls[i]]) st.refresh(s, static_cast<int>(i), options_.critical_threshold);
}

void DptssSelector::on_robot_added(const BeliefSnapshot& s, int robot) {
  if (robot < 0 || static_cast<std::size_t>(robot) + 1 != s.robots.size())
    throw InputError("DptssSelector: an added robot must be the last of the snapshot's robots");
  if (!state_ || !state_->ready) throw InputError("DptssSelector: on_robot_added before rebuild");
  if (s.mission == nullptr || !state_->g->describes(*s.mission) || s.tasks.size() != state_->g->n ||
      s.self < 0 || static_cast<std::size_t>(s.self) >= s.robots.size())
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  retag_team(s);
}

void DptssSelector::on_robot_failed(const BeliefSnapshot& s, int robot) {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: on_robot_failed before rebuild");
  if (s.mission == nullptr || !state_->g->describes(*s.mission) || s.tasks.size() != state_->g->n ||
      s.self < 0 || static_cast<std::size_t>(s.self) >= s.robots.size())
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  if (robot < 0 || static_cast<std::size_t>(robot) >= s.robots.size())
    throw InputError("DptssSelector: robot index " + std::to_string(robot) + " out of range");
  // Only a change of the number of alive robots per profile matters (see retag_team).
  retag_team(s);
}

void DptssSelector::on_costs_changed(const BeliefSnapshot& s) {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: used before rebuild");
  if (s.mission == nullptr || !state_->g->describes(*s.mission) || s.costs == nullptr)
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  State& st = *state_;
  for (auto& [cost, i] : st.actives) st.cost_key[static_cast<std::size_t>(i)] = cost = st.cost_of(s, i);
  // Usually nothing moved (an idle robot, a world without space): a check, not a sort.
  if (!std::is_sorted(st.actives.begin(), st.actives.end())) std::sort(st.actives.begin(), st.actives.end());
}

Decision DptssSelector::decide(const BeliefSnapshot& s) const {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: decide before rebuild");
  const State& st = *state_;
  const MissionGraph& g = *st.g;
  if (s.mission == nullptr || !g.describes(*s.mission) || s.tasks.size() != g.n || s.costs == nullptr)
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  if (s.self < 0 || static_cast<std::size_t>(s.self) >= s.robots.size() || s.current_task() != st.current)
    throw InputError("DptssSelector: self's commitment changed without on_task_changed()");

  Decision d;
  d.eligible = d.rough_schedule_size = st.n_eligible;
  d.active = st.actives.size();
  d.critical_size = st.crit.size();
  const std::size_t preview = options_.schedule_preview == 0 ? st.n_eligible : options_.schedule_preview;
  for (std::size_t k = 0; k < st.crit.size() && k < preview; ++k) d.critical.push_back(st.crit[k].second);

  // Algorithm 2: reserve capacity for every critical task; if it does not suffice, the mission is
  // believed unachievable and the reservation is dropped.
  double R = s.curcs;
  for (const auto& [key, c] : st.crit) {
    R -= g.reqcs[static_cast<std::size_t>(c)];
    if (R < 0) {
      d.achievable = false;
      R = s.curcs;
      break;
    }
  }
  const auto passes = [&](const Keyed& a) {
    const auto u = static_cast<std::size_t>(a.second);
    return std::isfinite(a.first) && (a.second == st.current || (st.flags[u] & kCritical) || R - g.reqcs[u] >= 0);
  };
  int ts = -1;
  if (options_.select_from == DptssOptions::SelectFrom::top) {
    if (!st.actives.empty() && passes(st.actives.front())) ts = st.actives.front().second;
  } else {
    for (const auto& a : st.actives)
      if (passes(a)) { ts = a.second; break; }
  }

  // Algorithm 3.
  if (ts >= 0) {
    d.task = ts;
    const auto u = static_cast<std::size_t>(ts);
    if (ts == st.current)
      d.kind = DecisionKind::continue_current;
    else if (s.tasks[u].reqno <= 1 && st.classes.info(st.cls[u]).others == 0)
      d.kind = DecisionKind::begin_directly;
    else
      d.kind = DecisionKind::auction;
  } else {
    // t_s = φ, so "t_s ∈ T_ie" is read as: the best coalition in execution self could join.
    double best = std::numeric_limits<double>::infinity();
    for (const int j : st.joinable) {
      const auto u = static_cast<std::size_t>(j);
      const TaskBelief& b = s.tasks[u];
      if (R - g.reqcs[u] < 0) continue;
      const double jc = s.costs->join_cost(j);
      if (std::isnan(jc) || jc < 0)
        throw InputError("cost oracle: join cost " + std::to_string(jc) + " for task '" + g.mission->tasks()[u].id + "'");
      const bool understaffed = static_cast<int>(b.coalition.size()) < b.reqno;
      const bool cheaper = options_.join_when == DptssOptions::JoinWhen::cheaper && jc < b.precinfo.execution_cost;
      if ((understaffed || cheaper) && jc < best) {
        best = jc;
        d.task = j;
      }
    }
    d.kind = d.task >= 0 ? DecisionKind::join : DecisionKind::idle;
  }

  // Only S_R's head of active tasks: it is what t_s comes from, and the inactive tail would cost
  // an O(n + e) pass per decision (rough_schedule() gives it).
  for (std::size_t k = 0; k < st.actives.size() && k < preview; ++k) d.rough_schedule.push_back(st.actives[k].second);
  return d;
}

namespace {

bool has(const std::unique_ptr<DptssSelector::State>& st, int task, std::uint8_t bit) {
  if (!st || !st->ready) throw InputError("DptssSelector: queried before rebuild");
  if (task < 0 || static_cast<std::uint32_t>(task) >= st->g->n)
    throw InputError("DptssSelector: task index " + std::to_string(task) + " out of range");
  return (st->flags[static_cast<std::size_t>(task)] & bit) != 0;
}

std::vector<int> with(const std::unique_ptr<DptssSelector::State>& st, std::uint8_t bit, std::uint8_t without) {
  std::vector<int> out;
  if (!st || !st->ready) throw InputError("DptssSelector: queried before rebuild");
  for (std::uint32_t i = 0; i < st->g->n; ++i)
    if ((st->flags[i] & bit) && !(st->flags[i] & without)) out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace

bool DptssSelector::suitable(int t) const { return has(state_, t, kSuitable); }
bool DptssSelector::executable(int t) const { return has(state_, t, kExecutable); }
bool DptssSelector::eligible(int t) const { return has(state_, t, kEligible); }
bool DptssSelector::active(int t) const { return has(state_, t, kActive); }
bool DptssSelector::critical(int t) const { return has(state_, t, kCritical); }
double DptssSelector::criticality(int t) const {
  return has(state_, t, kSuitable) ? state_->classes.info(state_->cls[static_cast<std::size_t>(t)]).pct : 0.0;
}
int DptssSelector::other_suitable_robots(int t) const {
  has(state_, t, 0);
  return state_->classes.info(state_->cls[static_cast<std::size_t>(t)]).others;
}
std::vector<int> DptssSelector::eligible_tasks() const { return with(state_, kEligible, 0); }
std::vector<int> DptssSelector::inactive_tasks() const { return with(state_, kEligible, kActive); }
std::vector<int> DptssSelector::active_tasks() const {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: queried before rebuild");
  std::vector<int> out;
  for (const auto& a : state_->actives) out.push_back(a.second);
  return out;
}
std::vector<int> DptssSelector::critical_list() const {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: queried before rebuild");
  std::vector<int> out;
  for (const auto& c : state_->crit) out.push_back(c.second);
  return out;
}
std::vector<int> DptssSelector::joinable_tasks() const {
  if (!state_ || !state_->ready) throw InputError("DptssSelector: queried before rebuild");
  return state_->joinable;
}

std::vector<int> DptssSelector::rough_schedule(const BeliefSnapshot& s) const {
  std::vector<int> out = active_tasks();
  if (s.mission == nullptr || !state_->g->describes(*s.mission) || s.costs == nullptr)
    throw InputError("DptssSelector: the snapshot is not of the mission the selector was built for");
  for (const int i : state_->inactive_part(s, state_->g->n)) out.push_back(i);
  return out;
}

std::size_t DptssSelector::memory_bytes() const {
  if (!state_) return sizeof(*this);
  const State& st = *state_;
  return sizeof(*this) + sizeof(State) + st.g->memory_bytes() + st.classes.memory_bytes() +
         st.cls.capacity() * sizeof(std::uint32_t) + st.unmet.capacity() * sizeof(std::int32_t) + st.counted.capacity() +
         st.flags.capacity() + (st.cost_key.capacity() + st.pct_key.capacity()) * sizeof(double) +
         (st.actives.capacity() + st.crit.capacity()) * sizeof(Keyed) + st.joinable.capacity() * sizeof(int);
}

}  // namespace demir::selection
