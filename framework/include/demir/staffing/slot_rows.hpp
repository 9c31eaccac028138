#pragma once
// The staffing rule on the config's own representation (robot specs and a task's slots), for
// the parts that judge a team as written: validation (can the team ever do a task) and the
// runner's stop rule (can the robots still alive).
#include <demir/core/export.hpp>
#include <demir/mission/task.hpp>
#include <demir/mission/team.hpp>
#include <demir/staffing/staffing.hpp>

#include <string>
#include <vector>

namespace demir::staffing {

// A robot fits a slot of a task when it has the slot's capabilities and those the task's type
// asks of every robot (`type_caps`, sorted), and at least the task's reqcs of capacity.
[[nodiscard]] DEMIR_API bool fits(const RobotSpec& robot, const Slot& slot, const std::vector<std::string>& type_caps,
                                  double reqcs);
// The slots of `slots` a robot fits, as a row for max_filled/can_fill/assign.
[[nodiscard]] DEMIR_API SlotRow slot_row(const RobotSpec& robot, const std::vector<Slot>& slots,
                                         const std::vector<std::string>& type_caps, double reqcs);

}  // namespace demir::staffing
