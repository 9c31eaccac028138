#include "stop_rule.hpp"

#include <demir/staffing/reqno_rule.hpp>
#include <demir/staffing/slot_rows.hpp>

#include <algorithm>
#include <cstdio>

namespace demir::sim {

StopRule::StopRule(const RunConfig& config, const std::map<std::string, std::shared_ptr<TaskType>>& types,
                   const FailureSchedule& failures)
    : config_(config), types_(types), failures_(failures), livelock_(config.max_task_failures, config.stall_timeout) {
  for (const auto& t : config.mission.tasks()) reqno_[t.id] = t.reqno();
}

bool StopRule::admit(const agent::Event& e) {
  if (e.type == "task_achieved" && !achieved_.insert(e.task).second) return false;
  livelock_.on_event(e);
  return true;
}

void StopRule::kept(const agent::Event& e) {
  if (e.type == "reqno_changed" && e.reqno) reqno_[e.task] = std::max(reqno_[e.task], *e.reqno), restaff_ = true;
  if (e.type == "robot_failed") restaff_ = true;
}

// Can the robots still alive ever do this task (its slots, with the reqno it now has)?
bool StopRule::staffable(const Task& t) const {
  auto req = types_.at(t.type)->required_capabilities();
  std::sort(req.begin(), req.end());
  const auto slots = staffing::slots_for_reqno(t.slots, reqno_.at(t.id));
  std::vector<int> counts;
  for (const auto& s : slots) counts.push_back(s.count);
  std::vector<staffing::SlotRow> alive;
  for (const auto& r : config_.team.robots)
    if (!failures_.failed(r.id)) alive.push_back(staffing::slot_row(r, slots, req, t.reqcs));
  return staffing::can_fill(counts, alive);
}

std::string StopRule::check(double now, bool log_full) {
  if (achieved()) return "achieved";
  if (restaff_) {
    restaff_ = false;
    for (const auto& t : config_.mission.tasks())
      if (!achieved_.count(t.id) && !staffable(t)) return "unachievable: no robots left for " + t.id;
  }
  if (auto why = livelock_.stop(now)) return std::move(*why);
  if (log_full) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", config_.max_event_log_mb);
    return std::string("event log limit: events.jsonl reached max_event_log_mb = ") + limit + " MB";
  }
  if (now + config_.time_step > config_.time_limit + 1e-9) return "time limit";
  return "";
}

}  // namespace demir::sim
