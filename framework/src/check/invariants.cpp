#include <demir/check/invariants.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace demir::check {

namespace {

using Json = nlohmann::json;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// Kuhn's augmenting paths: can every slot unit get its own robot with the slot's capabilities?
bool try_assign(std::size_t unit, const std::vector<std::vector<std::size_t>>& fits, std::vector<int>& robot_of_unit,
                std::vector<int>& unit_of_robot, std::vector<char>& seen) {
  for (const std::size_t r : fits[unit]) {
    if (seen[r]) continue;
    seen[r] = 1;
    if (unit_of_robot[r] < 0 ||
        try_assign(static_cast<std::size_t>(unit_of_robot[r]), fits, robot_of_unit, unit_of_robot, seen)) {
      unit_of_robot[r] = static_cast<int>(unit);
      robot_of_unit[unit] = static_cast<int>(r);
      return true;
    }
  }
  return false;
}

bool slots_matched(const std::vector<Slot>& slots, const std::vector<const RobotSpec*>& robots) {
  std::vector<std::vector<std::size_t>> fits;
  for (const auto& slot : slots)
    for (int k = 0; k < slot.count; ++k) {
      std::vector<std::size_t> f;
      for (std::size_t r = 0; r < robots.size(); ++r)
        if (robots[r]->has_all(slot.capabilities)) f.push_back(r);
      fits.push_back(std::move(f));
    }
  std::vector<int> robot_of_unit(fits.size(), -1), unit_of_robot(robots.size(), -1);
  for (std::size_t u = 0; u < fits.size(); ++u) {
    std::vector<char> seen(robots.size(), 0);
    if (!try_assign(u, fits, robot_of_unit, unit_of_robot, seen)) return false;
  }
  return true;
}

class Checker {
 public:
  Checker(const Mission& mission, const Team& team, const InvariantOptions& options)
      : mission_(mission), team_(team), options_(options) {
    for (const auto& t : mission.tasks()) {
      tasks_[t.id].slots = t.slots;
      tasks_[t.id].reqno = t.reqno();
      tasks_[t.id].deps = t.deps;
    }
  }

  void event(int line, const std::string& text) {
    line_ = line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) return;
    Json e = Json::parse(text, nullptr, false);
    if (e.is_discarded() || !e.is_object()) return fail("format", "not a JSON object");
    if (!e.contains("t") || !e["t"].is_number() || !e.contains("type") || !e["type"].is_string())
      return fail("format", "an event needs a number `t` and a string `type`");
    const double t = e["t"].get<double>();
    if (!std::isfinite(t)) return fail("format", "`t` is not finite");
    if (t < now_) fail("format", "time goes backwards (" + std::to_string(t) + " after " + std::to_string(now_) + ")");
    now_ = std::max(now_, t);
    check_overlaps();
    const std::string type = e["type"].get<std::string>();
    std::vector<std::string> robots;
    if (e.contains("robots")) {
      if (!e["robots"].is_array()) return fail("format", "`robots` is not a list");
      for (const auto& r : e["robots"]) {
        if (!r.is_string()) return fail("format", "`robots` holds a non-string");
        robots.push_back(r.get<std::string>());
      }
    }
    for (const auto& r : robots)
      if (!team_.find(r)) fail("format", "unknown robot '" + r + "'");

    if (type == "robot_failed") {
      for (const auto& r : robots) {
        failed_at_.try_emplace(r, now_);
        fail_member(r);
        leave_all(r);
      }
      return;
    }
    if (type == "mission_end") {
      if (!e.contains("achieved") || !e["achieved"].is_boolean()) return fail("format", "mission_end needs a boolean `achieved`");
      end_line_ = line;
      reported_achieved_ = e["achieved"].get<bool>();
      return;
    }
    static const std::set<std::string> task_events{"task_started", "task_stopped", "task_achieved", "task_failed",
                                                   "reqno_changed"};
    if (!task_events.count(type)) return;  // auctions and the like carry no invariant here
    if (!e.contains("task") || !e["task"].is_string()) return fail("format", type + " needs a string `task`");
    const std::string id = e["task"].get<std::string>();
    const auto it = tasks_.find(id);
    if (it == tasks_.end()) return fail("format", "unknown task '" + id + "'");
    TaskRecord& task = it->second;

    if (type == "reqno_changed") {
      if (!e.contains("reqno") || !e["reqno"].is_number_integer() || e["reqno"].get<long>() < 1)
        return fail("format", "reqno_changed needs an integer `reqno` >= 1");
      task.reqno = static_cast<int>(e["reqno"].get<long>());
      return;
    }
    if (task.achieved_line > 0 && type != "task_started" && type != "task_achieved" && leaving(task, robots)) return;
    if (task.achieved_line > 0) {
      fail("final", type + " for " + id + ", achieved already at line " + std::to_string(task.achieved_line));
      // Such a start is checked but not kept: its end is never logged (its members drop the task
      // silently once they learn it achieved, and the runner logs one achievement per task), so
      // keeping its members in it would report each later start of theirs as `exclusive` too.
      if (type == "task_started") start(id, task, robots, false);
      return;
    }
    if (type == "task_started") return start(id, task, robots);
    if (type == "task_achieved") {
      if (task.achieved_line == 0) {
        task.achieved_line = line;
        credit(id, task, robots);
        // A second coalition still at it (a duplicate not yet resolved) learns of it later.
        for (const auto& c : task.coalitions)
          for (const auto& r : c.members)
            if (std::find(robots.begin(), robots.end(), r) == robots.end()) task.duplicate_members[r] = now_;
      }
      end_all(id, task);
      return;
    }
    // task_stopped, task_failed: the named members leave.
    for (const auto& r : robots) leave(r, id);
  }

  std::vector<Violation> finish() {
    check_overlaps();
    line_ = end_line_;
    if (end_line_ > 0) {
      std::vector<std::string> open;
      for (const auto& t : mission_.tasks())
        if (tasks_.at(t.id).achieved_line == 0) open.push_back(t.id);
      if (reported_achieved_ && !open.empty())
        fail("completion", "the run reports achieved but " + std::to_string(open.size()) + " task(s) were not: " + join(open));
      if (!reported_achieved_ && open.empty() && !mission_.tasks().empty())
        fail("completion", "every task was achieved but the run reports not achieved");
    }
    return std::move(violations_);
  }

 private:
  struct TaskRecord {
    std::vector<Slot> slots;
    std::vector<std::string> deps;
    int reqno{1};
    int achieved_line{0};
    // Coalitions executing it: members still in, the time it started, and whether an overlap was reported.
    struct Coalition {
      std::set<std::string> members;
      double since{0.0};
      int line{0};
      // Since when a failed member left it unable to fill the task's slots, and who failed.
      std::optional<double> short_since;
      std::string lost;
      bool short_reported{false};
    };
    std::vector<Coalition> coalitions;
    std::optional<double> overlap_since;
    bool overlap_reported{false};
    // Members of another coalition executing it when it was achieved → that time: their stop
    // (a duplicate execution resolved, by a status older than the Achieved) is not a loss of the
    // achievement, if it comes within the duplicate window.
    std::map<std::string, double> duplicate_members;
  };

  // A stop or failure after the achievement by members of a duplicate coalition, in time.
  bool leaving(TaskRecord& task, const std::vector<std::string>& robots) {
    if (robots.empty()) return false;
    for (const auto& r : robots) {
      const auto d = task.duplicate_members.find(r);
      if (d == task.duplicate_members.end() || now_ - d->second > options_.duplicate_window) return false;
    }
    for (const auto& r : robots) task.duplicate_members.erase(r);
    return true;
  }

  void fail(const std::string& invariant, const std::string& message) {
    violations_.push_back({line_, invariant, message});
  }

  void start(const std::string& id, TaskRecord& task, const std::vector<std::string>& robots, bool keep = true) {
    if (robots.empty()) return fail("format", "task_started for " + id + " names no robot");
    std::vector<std::string> missing;
    for (const auto& pid : task.deps) {
      const auto dep = tasks_.find(pid);
      if (dep == tasks_.end() || dep->second.achieved_line == 0) missing.push_back(pid);
    }
    if (!missing.empty()) fail("precedence", "task " + id + " started before " + join(missing) + " achieved");

    std::set<std::string> unique(robots.begin(), robots.end());
    if (unique.size() != robots.size()) fail("exclusive", "task_started for " + id + " names a robot twice");
    for (const auto& r : unique) {
      const auto at = in_.find(r);
      if (at != in_.end()) fail("exclusive", "robot " + r + " starts " + id + " while in " + at->second);
    }
    std::vector<const RobotSpec*> specs;
    for (const auto& r : unique)
      if (const auto* s = team_.find(r)) specs.push_back(s);
    check_slots(id, task, specs, static_cast<int>(unique.size()));
    if (!keep) return;

    for (const auto& r : unique) in_[r] = id;
    auto& c = task.coalitions.emplace_back();
    c.members = unique, c.since = now_, c.line = line_;
    if (task.coalitions.size() >= 2 && !task.overlap_since) {
      task.overlap_since = now_;
      task.overlap_reported = false;
    }
  }

  void check_slots(const std::string& id, const TaskRecord& task, const std::vector<const RobotSpec*>& specs, int size) {
    if (size != task.reqno) {
      fail("slots", "task " + id + " started with " + std::to_string(size) + " robot(s), it needs " + std::to_string(task.reqno));
      return;
    }
    // A run-time reqno change rescales a single slot; with several slots the declared ones must still be covered.
    std::vector<Slot> slots = task.slots;
    if (slots.size() == 1) slots[0].count = task.reqno;
    if (!slots_matched(slots, specs)) fail("slots", "the coalition of " + id + " cannot fill its slots with its capabilities");
  }

  // A robot failed: every coalition it was in that can no longer fill its task's slots without
  // it is short from now on (until it stops, is restaffed or the detection window passes).
  void fail_member(const std::string& robot) {
    for (auto& [id, task] : tasks_)
      for (auto& c : task.coalitions) {
        if (!c.members.count(robot)) continue;
        // Already short: another member failing restarts the clock, as it may be the one that
        // was to notice the first failure (the leader), and the rest need the window to notice it.
        if (c.short_since) {
          if (!c.short_reported) c.short_since = now_, c.lost = robot;
          continue;
        }
        std::vector<const RobotSpec*> left;
        for (const auto& m : c.members)
          if (m != robot)
            if (const auto* s = team_.find(m)) left.push_back(s);
        if (!fills(task, left)) c.short_since = now_, c.lost = robot;
      }
  }

  [[nodiscard]] bool fills(const TaskRecord& task, const std::vector<const RobotSpec*>& specs) const {
    if (static_cast<int>(specs.size()) < task.reqno) return false;
    std::vector<Slot> slots = task.slots;
    if (slots.size() == 1) slots[0].count = task.reqno;
    return slots_matched(slots, specs);
  }

  // task_achieved: none of the robots it names failed before (beyond the grace), and no
  // coalition of the task was achieved while short of its slots.
  void credit(const std::string& id, const TaskRecord& task, const std::vector<std::string>& robots) {
    for (const auto& r : robots)
      if (const auto f = failed_at_.find(r); f != failed_at_.end() && f->second < now_ - options_.credit_grace - 1e-9) {
        std::ostringstream msg;
        msg << "task " << id << " achieved crediting " << r << ", which failed at t=" << f->second << " s";
        fail("credited", msg.str());
      }
    for (const auto& c : task.coalitions)
      if (c.short_since && !c.short_reported && *c.short_since < now_ - options_.credit_grace - 1e-9) {
        std::ostringstream msg;
        msg << "task " << id << " achieved by a coalition short of its slots since t=" << *c.short_since << " s ("
            << c.lost << " failed)";
        fail("short", msg.str());
      }
  }

  void leave(const std::string& robot, const std::string& id) {
    const auto at = in_.find(robot);
    if (at != in_.end() && at->second == id) in_.erase(at);
    auto& task = tasks_.at(id);
    for (auto& c : task.coalitions) c.members.erase(robot);
    prune(task);
  }

  void leave_all(const std::string& robot) {
    const auto at = in_.find(robot);
    if (at == in_.end()) return;
    const std::string id = at->second;  // a copy: leave() erases the entry it lives in
    leave(robot, id);
  }

  void end_all(const std::string& id, TaskRecord& task) {
    for (auto& c : task.coalitions)
      for (const auto& r : c.members) {
        const auto at = in_.find(r);
        if (at != in_.end() && at->second == id) in_.erase(at);
      }
    task.coalitions.clear();
    prune(task);
  }

  void prune(TaskRecord& task) {
    std::erase_if(task.coalitions, [](const auto& c) { return c.members.empty(); });
    if (task.coalitions.size() < 2) task.overlap_since.reset();
  }

  // Reports an overlap once, as soon as it has lasted longer than the window; the same for a
  // coalition working short of its slots after a member failed.
  void check_overlaps() {
    for (auto& [id, task] : tasks_)
      for (auto& c : task.coalitions) {
        if (!c.short_since || c.short_reported || now_ - *c.short_since <= options_.detection_window) continue;
        std::ostringstream msg;
        msg << "the coalition of " << id << " started at t=" << c.since << " s still works short of its slots "
            << now_ - *c.short_since << " s after " << c.lost << " failed (window " << options_.detection_window
            << " s)";
        fail("short", msg.str());
        c.short_reported = true;
      }
    for (auto& [id, task] : tasks_) {
      if (!task.overlap_since || task.overlap_reported) continue;
      if (now_ - *task.overlap_since > options_.duplicate_window) {
        std::ostringstream msg;
        msg << "task " << id << " executed by " << task.coalitions.size() << " coalitions at once since t="
            << *task.overlap_since << " s (window " << options_.duplicate_window << " s)";
        fail("duplicate", msg.str());
        task.overlap_reported = true;
      }
    }
  }

  const Mission& mission_;
  const Team& team_;
  InvariantOptions options_;
  std::map<std::string, TaskRecord> tasks_;
  std::map<std::string, std::string> in_;  // robot → the task it is in
  std::map<std::string, double> failed_at_;  // robot → when it failed
  std::vector<Violation> violations_;
  double now_{0.0};
  int line_{0};
  int end_line_{0};
  bool reported_achieved_{false};
};

}  // namespace

std::vector<Violation> check_invariants(std::istream& events, const Mission& mission, const Team& team,
                                        const InvariantOptions& options) {
  Checker checker(mission, team, options);
  std::string text;
  int line = 0;
  while (std::getline(events, text)) checker.event(++line, text);
  return checker.finish();
}

std::vector<Violation> check_invariants(const std::string& events_path, const Mission& mission, const Team& team,
                                        const InvariantOptions& options) {
  std::ifstream in(events_path);
  if (!in) throw std::runtime_error("cannot open " + events_path);
  return check_invariants(in, mission, team, options);
}

std::string format_violations(const std::vector<Violation>& violations, const std::string& file) {
  std::string out;
  for (const auto& v : violations)
    out += file + ":" + std::to_string(v.line) + ": [" + v.invariant + "] " + v.message + "\n";
  return out;
}

}  // namespace demir::check
