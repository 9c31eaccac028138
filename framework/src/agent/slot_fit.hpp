#pragma once
// Which robots of the team can fill which of a task's slots, as this agent believes (capability
// masks built once, reqno as changed at run time), and whether the robots free now can staff a
// task. The matching itself is the staffing module's (demir/staffing).
#include <demir/agent/beliefs.hpp>
#include <demir/interfaces/task_type.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace demir::agent {

class SlotFit {
 public:
  // `types`: each task's type as loaded, by task index (null: none).
  SlotFit(const Mission& mission, const Beliefs& beliefs, const std::vector<const TaskType*>& types);

  [[nodiscard]] bool suitable(int robot, int task) const;  // by robot index
  // The task's slots with its run-time reqno applied.
  [[nodiscard]] std::vector<Slot> slots(int task) const;
  // The robots of `ranked` (best first) that fill the task's slots with `keep`, or none if they
  // cannot.
  [[nodiscard]] std::optional<std::vector<std::string>> fill(int task, const std::vector<std::string>& keep,
                                                             const std::vector<std::string>& ranked) const;
  // The same by robot index (-1 = not of the team): the check of every robot per decision.
  [[nodiscard]] std::optional<std::vector<int>> fill(int task, const std::vector<int>& keep,
                                                     const std::vector<int>& ranked) const;
  // Whether the robots believed alive and free to join can fill the task's slots now.
  [[nodiscard]] bool staffable_now(int task) const;
  // The task needs robots this one cannot hear now (presumed failed, over a short radio).
  [[nodiscard]] bool needs_unheard(int task) const;

 private:
  [[nodiscard]] bool fits(const std::vector<std::string>& caps, const std::vector<std::string>& slot_caps,
                          int task) const;
  // The same for robot index r, by capability mask (slot_mask = mask_of(slot_caps)).
  [[nodiscard]] bool fits(int r, const std::vector<std::string>& slot_caps, std::uint64_t slot_mask, int task) const;
  [[nodiscard]] std::uint64_t mask_of(const std::vector<std::string>& caps) const;  // the bits of those named

  const Mission& mission_;
  const Beliefs& beliefs_;
  // By task index: its type's required capabilities, sorted (empty optional: no such type
  // loaded). fits() asked the plugin and sorted its answer for every robot it checked.
  std::vector<std::optional<std::vector<std::string>>> required_;
  // The mission's capabilities as bits (at most 64, else `masks` is off and fits() compares
  // names): each robot's (by index), each task's required ones and each task's slots' (by task
  // index, in the mission's slot order; a run-time reqno changes counts, not capabilities).
  std::map<std::string, int> bit_;
  bool masks_{true};
  std::vector<std::uint64_t> robot_, required_mask_;
  std::vector<std::vector<std::uint64_t>> slot_masks_;
};

}  // namespace demir::agent
