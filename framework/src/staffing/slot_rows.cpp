#include <demir/staffing/slot_rows.hpp>

namespace demir::staffing {

bool fits(const RobotSpec& robot, const Slot& slot, const std::vector<std::string>& type_caps, double reqcs) {
  return robot.has_all(slot.capabilities) && robot.has_all(type_caps) && robot.capacity >= reqcs;
}

SlotRow slot_row(const RobotSpec& robot, const std::vector<Slot>& slots, const std::vector<std::string>& type_caps,
                 double reqcs) {
  SlotRow row = 0;
  for (std::size_t k = 0; k < slots.size() && k < kMaxSlots; ++k)
    if (fits(robot, slots[k], type_caps, reqcs)) row |= slot_bit(k);
  return row;
}

}  // namespace demir::staffing
