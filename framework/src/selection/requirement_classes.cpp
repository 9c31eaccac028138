#include "requirement_classes.hpp"

#include <demir/staffing/reqno_rule.hpp>
#include <demir/staffing/staffing.hpp>

#include <algorithm>
#include <map>

namespace demir::selection::detail {

namespace {

bool fits(const std::vector<int>& have, const std::vector<int>& need) {
  return std::includes(have.begin(), have.end(), need.begin(), need.end());
}

}  // namespace

std::vector<int> counts_for(const Requirement& r, int reqno) {
  std::vector<std::size_t> generality;
  for (const auto& caps : r.slot_caps) generality.push_back(caps.size());
  return staffing::counts_for_reqno(r.counts, generality, reqno);
}

ClassInfo RequirementClasses::compute(const Requirement& r, int reqno) const {
  const std::vector<int> counts = counts_for(r, reqno);
  const std::size_t S = counts.size(), P = profiles_.size();
  std::vector<char> fit(P * S, 0);  // fit[p * S + k]: profile p can fill slot k
  std::vector<staffing::SlotRow> rows(P, 0);
  std::vector<int> supply(P);
  ClassInfo info;
  for (std::size_t p = 0; p < P; ++p) {
    supply[p] = profiles_[p].alive;
    bool any = false;
    // A slot whose count dropped to 0 has no place to fill: nobody fits it.
    for (std::size_t k = 0; k < S; ++k)
      if ((fit[p * S + k] = counts[k] > 0 && fits(profiles_[p].caps, r.slot_caps[k])) != 0) {
        any = true;
        rows[p] |= staffing::slot_bit(k);
      }
    if (any) info.others += profiles_[p].alive;
  }
  const auto self = static_cast<std::size_t>(self_profile_);
  for (std::size_t k = 0; k < S; ++k) {
    if (!fit[self * S + k]) continue;
    info.suitable = true;
    int fitting = 0;
    for (std::size_t p = 0; p < P; ++p)
      if (fit[p * S + k]) fitting += profiles_[p].alive;
    info.pct = std::max(info.pct, static_cast<double>(counts[k]) / fitting);  // fitting >= 1: self
  }
  if (info.suitable) --info.others;
  int need = 0;
  for (int c : counts) need += c;
  info.executable = reqno <= need && staffing::max_filled(counts, rows, supply) >= need;
  return info;
}

std::vector<char> RequirementClasses::set_team(const MissionGraph& g, const BeliefSnapshot& s) {
  const bool fresh = g_ != &g;
  if (fresh) {
    g_ = &g;
    keys_.clear();
    extra_.clear();
    infos_.clear();
    robot_caps_.clear();
    for (std::uint32_t r = 0; r < g.reqs.size(); ++r) keys_.emplace_back(r, g.reqs[r].reqno);
  }
  bool same_team = !fresh && robot_caps_.size() == s.robots.size() && self_ == s.self;
  const bool vouched = BeliefSnapshot::unchanged(s.team_version, team_version_);  // the capabilities
  for (std::size_t k = 0; same_team && !vouched && k < s.robots.size(); ++k)
    same_team = robot_caps_[k] == s.robots[k].capabilities;
  team_version_ = s.team_version;
  if (!same_team) {
    // Profiles over the capabilities the mission names; others cannot matter.
    std::map<std::vector<int>, int> ids;
    profiles_.clear();
    robot_caps_.clear();
    robot_profile_.clear();
    self_ = s.self;
    for (std::size_t k = 0; k < s.robots.size(); ++k) {
      std::vector<int> caps;
      for (const auto& c : s.robots[k].capabilities)
        if (const auto it = g.cap_ids.find(c); it != g.cap_ids.end()) caps.push_back(it->second);
      std::sort(caps.begin(), caps.end());
      caps.erase(std::unique(caps.begin(), caps.end()), caps.end());
      const auto [it, added] = ids.emplace(caps, static_cast<int>(profiles_.size()));
      if (added) profiles_.push_back({std::move(caps), 0});
      robot_profile_.push_back(it->second);
      robot_caps_.push_back(s.robots[k].capabilities);
    }
    self_profile_ = robot_profile_[static_cast<std::size_t>(s.self)];
  }
  std::vector<int> alive(profiles_.size(), 0);
  for (std::size_t k = 0; k < s.robots.size(); ++k)
    // Self is running, so it counts whatever others believe about it.
    if (s.robots[k].alive || s.unheard_count || static_cast<int>(k) == s.self)
      ++alive[static_cast<std::size_t>(robot_profile_[k])];
  bool same_alive = same_team;
  for (std::size_t p = 0; p < profiles_.size(); ++p) {
    same_alive &= profiles_[p].alive == alive[p];
    profiles_[p].alive = alive[p];
  }
  std::vector<char> changed(keys_.size(), 0);
  if (same_alive) return changed;
  infos_.resize(keys_.size());
  for (std::size_t c = 0; c < keys_.size(); ++c) {
    const ClassInfo next = compute(g.reqs[keys_[c].first], keys_[c].second);
    changed[c] = fresh || !(next == infos_[c]);
    infos_[c] = next;
  }
  return changed;
}

std::uint32_t RequirementClasses::changed_class(std::uint32_t r, int reqno) {
  const std::uint64_t key = (static_cast<std::uint64_t>(r) << 32) | static_cast<std::uint32_t>(reqno);
  const auto [it, added] = extra_.emplace(key, static_cast<std::uint32_t>(keys_.size()));
  if (added) {
    keys_.emplace_back(r, reqno);
    infos_.push_back(compute(g_->reqs[r], reqno));
  }
  return it->second;
}

std::size_t RequirementClasses::memory_bytes() const {
  std::size_t b = sizeof(*this) + keys_.capacity() * sizeof(keys_[0]) + infos_.capacity() * sizeof(ClassInfo) +
                  extra_.size() * (sizeof(std::uint64_t) + sizeof(std::uint32_t) + 2 * sizeof(void*));
  for (const auto& p : profiles_) b += sizeof(p) + p.caps.capacity() * sizeof(int);
  return b;
}

}  // namespace demir::selection::detail
