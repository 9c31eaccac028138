// The agent's costs (docs/dptss.md) and its back-off from tasks that failed here
// (docs/allocation.md, Livelock).
#include "context.hpp"

#include <algorithm>
#include <cmath>

namespace demir::agent {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double Context::cost_from(int t, const Pose2& from) const {
  const auto i = static_cast<std::size_t>(t);
  const CostFunction* f = cost_function_of[i];
  if (!f) return kInf;
  auto& m = cost_memo_[i];
  if (m.valid && m.view == view.version() && m.from.position == from.position && m.from.heading == from.heading)
    return m.cost;
  const double c = f->cost(CostQuery{task(t), setup.spec, from, view, type_of[i]});
  m = {from, view.version(), std::isnan(c) ? kInf : c, true};
  return m.cost;
}

Pose2 Context::final_pose(const Commitment& c) const {
  const auto& tk = task(c.task);
  if (const TaskType* type = type_of[static_cast<std::size_t>(c.task)]) {
    if (const auto at = type->final_location(tk, view)) return Pose2{*at, state.pose.heading};
    if (const auto at = type->start_location(tk, view)) return Pose2{*at, state.pose.heading};
  }
  return state.pose;
}

double Context::remaining(const Commitment& c) const {
  const TaskType* type = type_of[static_cast<std::size_t>(c.task)];
  const double duration = type ? type->estimated_duration(task(c.task), view) : 0;
  if (c.started) return std::max(0.0, c.started_at + duration - now);
  return cost_from(c.task, state.pose);
}

// A task whose reqcs exceeds the consumable capacity left is out of reach: its cost is
// infinite, so the robot neither selects nor bids for it (docs/dptss.md, capacity).
bool Context::affordable(int t) const { return task(t).reqcs <= beliefs.snapshot().curcs; }

double Context::my_cost(int t) const {
  if (!affordable(t) || backing_off(t)) return kInf;
  // A busy robot would begin after its current task, in a state not known yet (what it holds
  // then): only its back-off counts.
  if (!cur) return barred_now(t) ? kInf : cost_from(t, state.pose);
  return remaining(*cur) + cost_from(t, final_pose(*cur));
}

// Growing delay: heartbeat_period after the first failure, doubling with each one, at most 32
// periods, so a task that fails for this robot every time costs the team ever less of its time,
// while a transient failure (knocked off course, a robot in the way) is retried soon.
void Context::back_off(int t) {
  auto& b = backoff_[t];
  ++b.failures;
  b.until = now + setup.config.heartbeat_period * std::ldexp(1.0, std::min(b.failures - 1, 5));
  retry_after[t] = std::max(retry_after[t], b.until);
  backoff_wake_ = std::min(backoff_wake_, b.until);
}

bool Context::backing_off(int t) const {
  const auto it = backoff_.find(t);
  return it != backoff_.end() && now < it->second.until;
}

bool Context::barred_now(int t) const {
  if (backing_off(t)) return true;
  const TaskType* type = type_of[static_cast<std::size_t>(t)];
  return type && !type->can_begin(task(t), state);
}

void Context::wake_from_backoff() {
  if (now < backoff_wake_) return;
  dirty = true;
  backoff_wake_ = kInf;
  for (const auto& [t, b] : backoff_)
    if (b.until > now) backoff_wake_ = std::min(backoff_wake_, b.until);
}

}  // namespace demir::agent
