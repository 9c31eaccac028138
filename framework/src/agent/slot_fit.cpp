#include "slot_fit.hpp"

#include <demir/staffing/reqno_rule.hpp>
#include <demir/staffing/staffing.hpp>

#include <algorithm>

namespace demir::agent {

SlotFit::SlotFit(const Mission& mission, const Beliefs& beliefs, const std::vector<const TaskType*>& types)
    : mission_(mission), beliefs_(beliefs) {
  for (const TaskType* type : types) {
    if (!type) {
      required_.emplace_back();
      continue;
    }
    auto req = type->required_capabilities();
    std::sort(req.begin(), req.end());
    required_.emplace_back(std::move(req));
  }
  // Capability masks, when the mission names at most 64 capabilities (slots and task types).
  auto name = [&](const std::string& c) {
    if (bit_.size() < 64) bit_.try_emplace(c, static_cast<int>(bit_.size()));
    else if (!bit_.count(c)) masks_ = false;
  };
  for (const auto& t : mission_.tasks())
    for (const auto& s : t.slots)
      for (const auto& c : s.capabilities) name(c);
  for (const auto& req : required_)
    if (req)
      for (const auto& c : *req) name(c);
  for (const auto& r : beliefs_.snapshot().robots) robot_.push_back(mask_of(r.capabilities));
  for (const auto& req : required_) required_mask_.push_back(req ? mask_of(*req) : 0);
  for (const auto& t : mission_.tasks()) {
    auto& masks = slot_masks_.emplace_back();
    for (const auto& s : t.slots) masks.push_back(mask_of(s.capabilities));
  }
}

std::vector<Slot> SlotFit::slots(int t) const {
  return staffing::slots_for_reqno(mission_.tasks()[static_cast<std::size_t>(t)].slots, beliefs_.task(t).reqno);
}

bool SlotFit::fits(const std::vector<std::string>& caps, const std::vector<std::string>& slot_caps, int t) const {
  auto has = [&](const std::vector<std::string>& need) {
    return std::includes(caps.begin(), caps.end(), need.begin(), need.end());
  };
  const auto& req = required_[static_cast<std::size_t>(t)];
  return req && has(slot_caps) && has(*req);
}

bool SlotFit::fits(int r, const std::vector<std::string>& slot_caps, std::uint64_t slot_mask, int t) const {
  if (!masks_) return fits(beliefs_.snapshot().robots[static_cast<std::size_t>(r)].capabilities, slot_caps, t);
  const std::uint64_t have = robot_[static_cast<std::size_t>(r)], need = slot_mask | required_mask_[static_cast<std::size_t>(t)];
  return required_[static_cast<std::size_t>(t)] && (have & need) == need;
}

std::uint64_t SlotFit::mask_of(const std::vector<std::string>& caps) const {
  std::uint64_t m = 0;
  for (const auto& c : caps)
    if (const auto it = bit_.find(c); it != bit_.end()) m |= std::uint64_t{1} << it->second;
  return m;
}

bool SlotFit::suitable(int r, int t) const {
  const auto& slots = mission_.tasks()[static_cast<std::size_t>(t)].slots;
  const auto& masks = slot_masks_[static_cast<std::size_t>(t)];
  for (std::size_t k = 0; k < slots.size(); ++k)
    if (fits(r, slots[k].capabilities, masks[k], t)) return true;
  return false;
}

std::optional<std::vector<int>> SlotFit::fill(int t, const std::vector<int>& keep, const std::vector<int>& ranked) const {
  // The slots with the run-time reqno (slots(), in the mission's order, so each has its mask in
  // slot_masks_); the staffing module matches robots to them.
  const auto slots = this->slots(t);
  const auto& masks = slot_masks_[static_cast<std::size_t>(t)];
  std::vector<int> counts;
  for (const auto& s : slots) counts.push_back(s.count);
  auto rows = [&](const std::vector<int>& robots) {
    std::vector<staffing::SlotRow> out;
    out.reserve(robots.size());
    for (const int r : robots) {
      staffing::SlotRow row = 0;
      for (std::size_t k = 0; r >= 0 && k < slots.size(); ++k)
        if (fits(r, slots[k].capabilities, masks[k], t)) row |= staffing::slot_bit(k);
      out.push_back(row);
    }
    return out;
  };
  const auto taken = staffing::choose(counts, rows(keep), rows(ranked));
  if (!taken) return std::nullopt;
  std::vector<int> chosen;
  chosen.reserve(taken->size());
  for (const std::size_t i : *taken) chosen.push_back(ranked[i]);
  return chosen;
}

std::optional<std::vector<std::string>> SlotFit::fill(int t, const std::vector<std::string>& keep,
                                                      const std::vector<std::string>& ranked) const {
  auto indices = [&](const std::vector<std::string>& ids) {
    std::vector<int> out;
    out.reserve(ids.size());
    for (const auto& id : ids) out.push_back(beliefs_.robot_index(id));
    return out;
  };
  const auto chosen = fill(t, indices(keep), indices(ranked));
  if (!chosen) return std::nullopt;
  std::vector<std::string> out;
  out.reserve(chosen->size());
  for (const int r : *chosen) out.push_back(beliefs_.robot_id(r));
  return out;
}

// Free to join: uncommitted, or on a solo task they would bid from. An auction that cannot fill
// the slots only costs every robot a round of messages, and on big teams these futile rounds
// dominate.
//
// Over a radio that does not reach across the arena, robots presumed failed count as free:
// silence mostly means out of range, and the task is staged for them (needs_unheard).
bool SlotFit::staffable_now(int t) const {
  const auto& robots = beliefs_.snapshot().robots;
  std::vector<int> free;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (!robots[r].alive) {
      if (beliefs_.snapshot().unheard_count) free.push_back(static_cast<int>(r));
      continue;
    }
    const int c = robots[r].task;
    const bool solo = c >= 0 && beliefs_.task(c).coalition.size() <= 1;
    if (c < 0 || solo || static_cast<int>(r) == beliefs_.snapshot().self) free.push_back(static_cast<int>(r));
  }
  return fill(t, {}, free).has_value();
}

bool SlotFit::needs_unheard(int t) const {
  if (!beliefs_.snapshot().unheard_count) return false;
  const auto& robots = beliefs_.snapshot().robots;
  std::vector<int> heard;
  for (std::size_t r = 0; r < robots.size(); ++r)
    if (robots[r].alive) heard.push_back(static_cast<int>(r));
  return !fill(t, {}, heard) && staffable_now(t);
}

}  // namespace demir::agent
