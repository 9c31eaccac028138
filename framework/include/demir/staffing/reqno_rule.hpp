#pragma once
// The one rule by which a task's reqno, changed at run time, maps onto its slots' counts
// (docs/allocation.md, "reqno changes at run time"; the paper's tasks have a single slot).
//
// An increase adds its places to the task's most general slot: the one with the fewest
// capabilities, the first of equals. A robot that fits a more specific slot usually fits the
// general one too, so this is where the extra places are easiest to staff, and it is the
// slot a heavier object's pushers fill. A decrease takes places from the most general slot
// first, then from the next most general, never below zero. The reqno is the slots' sum.
#include <demir/core/export.hpp>
#include <demir/mission/task.hpp>

#include <cstddef>
#include <vector>

namespace demir::staffing {

// counts[k] places in slot k, whose capability set has generality[k] entries (fewer = more
// general); returns the counts for `reqno` places in all.
[[nodiscard]] DEMIR_API std::vector<int> counts_for_reqno(std::vector<int> counts,
                                                          const std::vector<std::size_t>& generality, int reqno);
// The same on a task's slots.
[[nodiscard]] DEMIR_API std::vector<Slot> slots_for_reqno(std::vector<Slot> slots, int reqno);

}  // namespace demir::staffing
