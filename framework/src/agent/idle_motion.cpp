// What an idle robot does with its body (docs/allocation.md): it seeks news from out of range,
// or makes way for the robots coming to a task.
//
// Seeking (Partial connectivity): an idle robot whose task waits on a predecessor that nobody it
// hears holds or could take up goes where that predecessor is done, then where its own task is,
// until it hears what became of it. Over a radio that does not reach across the arena, the
// robots that achieved the predecessor may be out of range for good: they stay where they
// finished, and their Achieved and statuses never reach it (campaign seed 1, run3510, run8989,
// run4983, run5583, run9397, run7241: idle at the time limit, the predecessor achieved out of
// earshot).
//
// Making way (Livelock): where bodies collide, an idle robot left where its last task ended, on
// or beside the location of a task another robot is coming to, keeps that robot farther than the
// task's tolerance from the spot: it fails the task as stuck, again and again, until the task is
// declared unachievable or the time limit comes (campaign seed 1, run9263, run7173).
#include "idle_motion.hpp"

#include <demir/control/go_to_pose.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace demir::agent {

namespace {
// How near a location the seeker goes: well within range of whoever stands there, and not on
// the spot itself, where it would be in the way of the robot that works there.
double arrive_radius(double range) { return std::max(0.1, 0.25 * range); }
}  // namespace

RobotCommand IdleMotion::command(bool bound) {
  const auto sought = seek(bound);
  return sought ? *sought : make_way(bound);
}

std::optional<std::pair<int, Vec2>> IdleMotion::seek_target(bool bound) const {
  const auto& snap = c_.beliefs.snapshot();
  if (!c_.setup.spatial || !snap.unheard_count || c_.cur || c_.next || bound) return std::nullopt;
  const int self = snap.self;
  const int robots = static_cast<int>(c_.beliefs.robot_count());
  // No robot we hear holds it or could take it up: its news, when there is any, comes from out
  // of range. A predecessor one of them holds or could do reaches us when it is done (relayed).
  const auto silent = [&](int p) {
    for (const int r : c_.beliefs.task(p).coalition)
      if (r != self && c_.beliefs.alive(r)) return false;
    for (int r = 0; r < robots; ++r)
      if (r != self && c_.beliefs.alive(r) && c_.fit.suitable(r, p)) return false;
    return true;
  };
  const auto location = [&](int t) -> std::optional<Vec2> {
    const TaskType* type = c_.type_of[static_cast<std::size_t>(t)];
    return type ? type->start_location(c_.task(t), c_.view) : std::nullopt;
  };
  const Vec2 here = c_.state.pose.position;
  std::optional<std::pair<int, Vec2>> best;
  double nearest = std::numeric_limits<double>::infinity();
  const auto consider = [&](int t) {
    if (sought_.count(t)) return false;
    const auto at = location(t);
    if (!at) return false;
    if (const double d = (*at - here).norm(); d < nearest) nearest = d, best = std::pair{t, *at};
    return true;
  };
  const auto& preds = c_.beliefs.mission().predecessors();
  const auto n = preds.size();
  std::vector<char> seen(n);
  std::vector<int> stack;
  for (std::size_t i = 0; i < n; ++i) {
    const int t = static_cast<int>(i);
    if (c_.beliefs.achieved(t) || c_.beliefs.predecessors_achieved(t) || !c_.fit.suitable(self, t) || !std::isfinite(c_.my_cost(t)))
      continue;
    // The frontier: t's ancestors not known achieved whose own predecessors are (the ones being,
    // or to be, done now). Their locations first, then t's own: the robots that did them may
    // have gone on to t, to meet its other members there.
    std::fill(seen.begin(), seen.end(), 0);
    stack.assign(preds[i].begin(), preds[i].end());
    bool waits = false, pending = false;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      if (seen[static_cast<std::size_t>(a)] || c_.beliefs.achieved(a)) continue;
      seen[static_cast<std::size_t>(a)] = 1;
      if (!c_.beliefs.predecessors_achieved(a)) {
        const auto& up = preds[static_cast<std::size_t>(a)];
        stack.insert(stack.end(), up.begin(), up.end());
        continue;
      }
      if (!silent(a)) continue;
      waits = true;
      pending = consider(a) || pending;
    }
    if (waits && !pending) consider(t);
  }
  return best;
}

std::optional<RobotCommand> IdleMotion::seek(bool bound) {
  const auto target = seek_target(bound);
  if (!target) return std::nullopt;
  const auto& [t, at] = *target;
  control::GoToPoseOptions o;
  o.max_speed = c_.setup.spec.max_speed;
  o.tolerance = arrive_radius(c_.setup.radio_range);
  control::GoToPose drive(at, std::nullopt, o);
  const RobotCommand cmd = drive.step(c_.state);
  if (drive.done()) sought_.insert(t);  // there, and still nothing heard: the next place
  return cmd;
}

RobotCommand IdleMotion::make_way(bool bound) const {
  // Proximity sensors come with bodies that collide (box2d, ode); elsewhere nobody is in the way.
  if (!c_.setup.spatial || c_.state.proximity.empty() || c_.cur || c_.next || bound) return {};
  const double radius = c_.setup.spec.radius;
  const Vec2 here = c_.state.pose.position;
  Vec2 push = Vec2::Zero();
  double deepest = 0.0;
  for (std::size_t i = 0; i < c_.beliefs.snapshot().tasks.size(); ++i) {
    const int t = static_cast<int>(i);
    const auto& b = c_.beliefs.task(t);
    if (b.state() != TaskState::in_execution || b.coalition.empty()) continue;
    const TaskType* type = c_.type_of[i];
    const auto at = type ? type->start_location(c_.task(t), c_.view) : std::nullopt;
    if (!at) continue;
    // Room for its coalition gathered round the spot (3 radii each) and for this robot's body.
    const double clearance = (3.0 * std::max(b.reqno, 1) + 1.0) * radius + 0.02;
    const Vec2 away = here - *at;
    const double d = away.norm();
    if (d >= clearance) continue;
    const Vec2 dir = d > 1e-9 ? Vec2(away / d) : Vec2(std::cos(c_.state.pose.heading), std::sin(c_.state.pose.heading));
    push += dir * (clearance - d);
    deepest = std::max(deepest, clearance - d);
  }
  if (deepest <= 0.0) return {};
  // Inside the arena, off the walls.
  const auto& arena = c_.beliefs.mission().scenario.arena;
  Vec2 goal = here + push;
  goal.x() = std::clamp(goal.x(), 2.0 * radius, std::max(2.0 * radius, arena.x() - 2.0 * radius));
  goal.y() = std::clamp(goal.y(), 2.0 * radius, std::max(2.0 * radius, arena.y() - 2.0 * radius));
  control::GoToPoseOptions o;
  o.max_speed = c_.setup.spec.max_speed;
  o.tolerance = 0.25 * deepest;
  return control::GoToPose(goal, std::nullopt, o).step(c_.state);
}

}  // namespace demir::agent
