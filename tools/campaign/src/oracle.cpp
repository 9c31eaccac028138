#include <demir/campaign/oracle.hpp>

#include <demir/config/run_config.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>
#include <sstream>

namespace demir::campaign {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string seconds(double t) {
  std::ostringstream ss;
  ss << t << " s";
  return ss.str();
}

// Validation's staffing check (validate_staffing: a bipartite matching of robots to slot
// places, with each robot's capability and capacity) on the task alone and these robots,
// with what each has left. A reqno changed at run time rescales a single slot, as the
// invariant checker reads it; with several slots the declared ones must still be filled.
bool staffable(const Task& task, int reqno, const std::vector<const RobotSpec*>& alive,
               const std::map<std::string, double>& spent, const std::map<std::string, std::vector<std::string>>& extra) {
  Task t = task;
  t.deps.clear();
  if (t.slots.size() == 1) t.slots[0].count = reqno;
  Mission m;
  m.add(std::move(t));
  m.index();
  Team team;
  for (const auto* r : alive) {
    RobotSpec spec = *r;
    if (const auto it = spent.find(r->id); it != spent.end()) spec.capacity -= it->second;
    team.robots.push_back(std::move(spec));
  }
  try {
    validate_staffing(m, team, extra);
    return true;
  } catch (const InputErrors&) {
    return false;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

Achievability achievability(std::istream& events, const Mission& mission, const Team& team,
                            const std::map<std::string, std::vector<std::string>>& extra_caps) {
  // Per task: its reqno now, and the robots credited when it was achieved (line order).
  struct Record {
    int reqno{0};
    long achieved_at{-1};  // event number
    std::vector<std::string> credited;
  };
  std::map<std::string, Record> tasks;
  for (const auto& t : mission.tasks()) tasks[t.id].reqno = t.reqno();
  Achievability a;
  long last_failure_at = -1;
  std::string line;
  for (long n = 0; std::getline(events, line); ++n) {
    const auto e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object() || !e.contains("type") || !e["type"].is_string()) continue;
    const auto type = e["type"].get<std::string>();
    std::vector<std::string> robots;
    if (e.contains("robots") && e["robots"].is_array())
      for (const auto& r : e["robots"])
        if (r.is_string()) robots.push_back(r.get<std::string>());
    if (type == "robot_failed") {
      for (const auto& r : robots)
        if (std::find(a.failed.begin(), a.failed.end(), r) == a.failed.end()) a.failed.push_back(r);
      if (e.contains("t") && e["t"].is_number()) a.last_failure = e["t"].get<double>();
      last_failure_at = n;
      continue;
    }
    if (!e.contains("task") || !e["task"].is_string()) continue;
    const auto it = tasks.find(e["task"].get<std::string>());
    if (it == tasks.end()) continue;
    if (type == "reqno_changed" && e.contains("reqno") && e["reqno"].is_number_integer())
      it->second.reqno = e["reqno"].get<int>();
    if (type == "task_achieved" && it->second.achieved_at < 0) {
      it->second.achieved_at = n;
      it->second.credited = robots;
    }
  }

  const std::set<std::string> dead(a.failed.begin(), a.failed.end());
  std::vector<const RobotSpec*> alive;
  std::map<std::string, double> spent;
  for (const auto& r : team.robots)
    if (!dead.count(r.id)) alive.push_back(&r);
  for (const auto& t : mission.tasks()) {
    const auto& rec = tasks.at(t.id);
    if (rec.achieved_at >= 0 && rec.achieved_at < last_failure_at)
      for (const auto& r : rec.credited) spent[r] += t.reqcs;
  }
  for (const auto& t : mission.tasks()) {
    const auto& rec = tasks.at(t.id);
    if (rec.achieved_at >= 0 && rec.achieved_at < last_failure_at) continue;
    a.open.push_back(t.id);
    if (!staffable(t, rec.reqno, alive, spent, extra_caps)) a.unstaffable.push_back(t.id);
  }
  a.achievable = a.unstaffable.empty();
  return a;
}

std::vector<std::string> oracle_violations(const Achievability& a, const Ending& e, double time_limit) {
  std::vector<std::string> v;
  const bool at_limit = e.reason == "time limit";
  if (a.achievable && !e.achieved) {
    if (at_limit)
      v.push_back("time_limit: the mission was still achievable but not achieved within its bound of " +
                  seconds(time_limit));
    else
      v.push_back("gave_up: the mission was still achievable but the run ended at " + seconds(e.end_time) + " with '" +
                  e.reason + "'");
  }
  if (!a.achievable && e.achieved)
    v.push_back("achieved_unachievable: achieved although the surviving robots cannot staff " + join(a.unstaffable));
  if (!a.achievable && !e.achieved && at_limit)
    v.push_back("undetected: the surviving robots cannot staff " + join(a.unstaffable) +
                ", yet the run went on to its time limit");
  return v;
}

}  // namespace demir::campaign
