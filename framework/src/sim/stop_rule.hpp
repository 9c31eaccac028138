#pragma once
// When a run ends and why (docs/events.md, mission_end): every task achieved; a task the robots
// still alive can never staff (its slots, with the reqno it has now); the livelock rules (a task
// failed too often, progress stalled); the event log's bound; the time limit. Fed the events the
// runner logs, asked once per tick.
#include "failure_schedule.hpp"
#include "livelock_watch.hpp"

#include <demir/agent/event.hpp>
#include <demir/config/run_config.hpp>
#include <demir/interfaces/task_type.hpp>

#include <map>
#include <memory>
#include <set>
#include <string>

namespace demir::sim {

class StopRule {
 public:
  StopRule(const RunConfig& config, const std::map<std::string, std::shared_ptr<TaskType>>& types,
           const FailureSchedule& failures);
  // First sight of an event: false for a task_achieved of a task achieved before (achieved is
  // final, so it is logged once). Every event admitted counts for the livelock rules.
  [[nodiscard]] bool admit(const agent::Event& e);
  void kept(const agent::Event& e);  // an event the log kept: a reqno grown, a robot failed
  // After the tick at `now`: why the run ends, or "" to go on. `log_full`: events were dropped.
  [[nodiscard]] std::string check(double now, bool log_full);
  [[nodiscard]] bool achieved() const { return achieved_.size() == config_.mission.size(); }
  [[nodiscard]] std::size_t achieved_count() const { return achieved_.size(); }

 private:
  [[nodiscard]] bool staffable(const Task& t) const;

  const RunConfig& config_;
  const std::map<std::string, std::shared_ptr<TaskType>>& types_;
  const FailureSchedule& failures_;
  std::set<std::string> achieved_;
  std::map<std::string, int> reqno_;
  bool restaff_{true};  // staffability changes only when a robot fails or a reqno grows
  LivelockWatch livelock_;
};

}  // namespace demir::sim
