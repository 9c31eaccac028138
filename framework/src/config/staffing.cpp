// validate_staffing: the paper's Condition-1 checked before a run — a task whose slots no team
// could fill would stay open forever, so it is refused with the numbers that show why.
#include "error_list.hpp"

#include <demir/config/run_config.hpp>
#include <demir/staffing/slot_rows.hpp>

#include <algorithm>
#include <sstream>

namespace demir {

namespace {

std::string set_text(const std::vector<std::string>& caps) {
  if (caps.empty()) return "no particular capability";
  std::string s = "[";
  for (std::size_t i = 0; i < caps.size(); ++i) s += (i ? ", " : "") + caps[i];
  return s + "]";
}

std::string robots_text(const std::vector<const RobotSpec*>& robots) {
  std::string s;
  for (std::size_t i = 0; i < robots.size() && i < 8; ++i) s += (i ? ", " : "") + robots[i]->id;
  if (robots.size() > 8) s += ", ...";
  return s;
}

std::string plural(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string number(double x) {
  std::ostringstream ss;
  ss << x;
  return ss.str();
}

// For a capability nobody has, the likely misspelling among the team's own capabilities.
std::string missing_caps_hint(const std::vector<std::string>& need, const Team& team) {
  std::vector<std::string> all;
  for (const auto& r : team.robots) all.insert(all.end(), r.capabilities.begin(), r.capabilities.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::string hint;
  for (const auto& cap : need) {
    if (std::binary_search(all.begin(), all.end(), cap)) continue;
    hint += "; no robot has '" + cap + "'";
    const std::string near = nearest(cap, all);
    if (near.empty()) continue;
    hint += " (did you mean '" + near + "', which ";
    for (const auto& r : team.robots)
      if (r.has(near)) {
        hint += r.id;
        break;
      }
    hint += " has?)";
  }
  return hint;
}

}  // namespace

void validate_staffing(const Mission& mission, const Team& team,
                       const std::map<std::string, std::vector<std::string>>& extra_caps) {
  detail::ErrorList errs;
  for (const Task& task : mission.tasks()) {
    std::vector<std::string> extra;
    if (const auto it = extra_caps.find(task.type); it != extra_caps.end()) extra = it->second;
    std::sort(extra.begin(), extra.end());
    if (task.slots.size() > staffing::kMaxSlots) {
      errs.add(InputError(task.where, "task '" + task.id + "' has " + std::to_string(task.slots.size()) +
                                          " slots; at most " + std::to_string(staffing::kMaxSlots) + " are supported"));
      continue;
    }
    std::vector<int> counts;
    // Which slots each robot fits, filled while the slots are judged one by one: the matching
    // below needs the same verdicts, so staffing::fits runs once per robot and slot.
    std::vector<staffing::SlotRow> rows(team.robots.size(), 0);
    bool slots_ok = true;
    for (std::size_t si = 0; si < task.slots.size(); ++si) {
      const Slot& slot = task.slots[si];
      std::vector<std::string> need;
      std::set_union(slot.capabilities.begin(), slot.capabilities.end(), extra.begin(), extra.end(),
                     std::back_inserter(need));
      std::vector<const RobotSpec*> capable, able;  // for the message: which condition fails
      for (std::size_t ri = 0; ri < team.robots.size(); ++ri) {
        const RobotSpec& robot = team.robots[ri];
        if (!robot.has_all(need)) continue;  // nor can it fit: `need` is the slot's and the type's capabilities
        capable.push_back(&robot);
        if (!staffing::fits(robot, slot, extra, task.reqcs)) continue;
        able.push_back(&robot);
        rows[ri] |= staffing::slot_bit(si);
      }
      const std::size_t count = static_cast<std::size_t>(slot.count);
      const std::string slot_name = task.slots.size() > 1 ? " slot " + std::to_string(si + 1) : "";
      const std::string head = "task '" + task.id + "'" + slot_name + " needs " + plural(count, "robot", "robots") +
                               " with " + set_text(need);
      if (capable.size() < count) {
        errs.add(InputError(slot.where, head + ", but " +
                                            (capable.empty() ? std::string("no robot of the team has them")
                                                             : "only " + plural(capable.size(), "robot", "robots") +
                                                                   " of the team " + (capable.size() == 1 ? "has" : "have") +
                                                                   " them (" + robots_text(capable) + ")") +
                                            missing_caps_hint(need, team)));
        slots_ok = false;
      } else if (able.size() < count) {
        errs.add(InputError(slot.where, head + " and capacity >= " + number(task.reqcs) + " (reqcs), but only " +
                                            plural(able.size(), "robot", "robots") + " of the " +
                                            std::to_string(capable.size()) + " with them " +
                                            (able.size() == 1 ? "has" : "have") + " that capacity" +
                                            (able.empty() ? "" : " (" + robots_text(able) + ")")));
        slots_ok = false;
      }
      counts.push_back(slot.count);
    }
    if (!slots_ok || task.slots.size() < 2) continue;
    const int places = task.reqno();
    const int matched = staffing::max_filled(counts, rows);
    if (matched < places)
      errs.add(InputError(task.where, "task '" + task.id + "' needs " + std::to_string(places) +
                                          " robots in its slots together, but only " + std::to_string(matched) +
                                          " distinct robots of the team can fill them (a robot fills at most one slot)"));
  }
  errs.throw_if_any();
}

}  // namespace demir
