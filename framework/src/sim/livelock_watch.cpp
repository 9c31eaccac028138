#include "livelock_watch.hpp"

#include <cmath>
#include <cstdio>

namespace demir::sim {

// Progress is what moves the mission towards its end and cannot repeat for ever: a task
// achieved, a task started for the first time, and time during which a coalition executes a
// task (from task_started to its task_stopped, task_failed or task_achieved). Auctions, awards,
// gathering and failed attempts are not progress: they are what a livelock repeats.
void LivelockWatch::on_event(const agent::Event& e) {
  if (e.type == "task_achieved") {
    last_progress_ = e.t;
    executing_.erase(e.task);
  } else if (e.type == "task_started") {
    if (started_once_.insert(e.task).second) last_progress_ = e.t;
    executing_.insert(e.task);
  } else if (e.type == "task_stopped") {
    if (executing_.erase(e.task)) last_progress_ = e.t;
  } else if (e.type == "task_failed") {
    if (executing_.erase(e.task)) last_progress_ = e.t;
    // A coalition's members may each report the same failure at one instant: one failure.
    auto& f = failures_[e.task];
    f.last = e.reason;
    if (f.count > 0 && f.at == e.t) return;
    f.at = e.t;
    if (++f.count >= max_failures_ && given_up_.empty()) given_up_ = e.task;
  }
}

std::optional<std::string> LivelockWatch::stop(double now) {
  if (!given_up_.empty()) {
    const auto& f = failures_.at(given_up_);
    return "unachievable: " + given_up_ + " failed " + std::to_string(f.count) + " times (last: " + f.last + ")";
  }
  if (!executing_.empty()) last_progress_ = now;
  if (now - last_progress_ >= stall_timeout_ - 1e-9) {
    char since[32];
    std::snprintf(since, sizeof since, "%.2f", last_progress_);
    return "stalled: no progress for " + std::to_string(static_cast<long>(std::lround(stall_timeout_))) +
           " s (no task achieved, started for the first time or executing since t = " + since + " s)";
  }
  return std::nullopt;
}

}  // namespace demir::sim
