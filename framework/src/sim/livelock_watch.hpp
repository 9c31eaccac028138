#pragma once
// The runner's livelock rules (docs/allocation.md, "Livelock"): a task the team keeps failing is
// unachievable, and a run whose simulated progress stalls ends. Fed every event the runner logs;
// asked once per tick whether the run must stop and why.
#include <demir/agent/event.hpp>

#include <map>
#include <optional>
#include <set>
#include <string>

namespace demir::sim {

class LivelockWatch {
 public:
  // `max_failures`: task_failed events of one task after which it is unachievable.
  // `stall_timeout`: simulated s without progress after which the run has stalled.
  LivelockWatch(int max_failures, double stall_timeout) : max_failures_(max_failures), stall_timeout_(stall_timeout) {}

  void on_event(const agent::Event& e);
  // The stop reason at simulated time `now` (after the tick's events), or nullopt to go on.
  [[nodiscard]] std::optional<std::string> stop(double now);

 private:
  int max_failures_;
  double stall_timeout_;
  double last_progress_{0.0};
  std::set<std::string> started_once_;  // tasks that have ever started
  std::set<std::string> executing_;     // tasks between task_started and their stop, failure or achievement
  struct Failures {
    int count{0};
    double at{0.0};  // s, of the last one counted
    std::string last;
  };
  std::map<std::string, Failures> failures_;  // by task
  std::string given_up_;                      // the first task that reached max_failures
};

}  // namespace demir::sim
