#pragma once
// Suitability, executability and P_ct depend on a task only through its requirement (slots)
// and its current reqno, and on the team only through how many alive robots share each
// capability profile. Tasks are therefore grouped into classes (requirement, reqno) whose
// values are computed once per team change: O(#classes), not O(#tasks x #robots).
#include "mission_graph.hpp"

#include <demir/selection/belief_snapshot.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace demir::selection::detail {

struct ClassInfo {
  bool suitable{false};    // self fits at least one slot
  bool executable{false};  // the alive robots can be matched to all slots
  double pct{0.0};         // max over the slots self fits of count_s / #alive robots fitting s
  int others{0};           // alive robots other than self fitting at least one slot

  friend bool operator==(const ClassInfo&, const ClassInfo&) = default;
};

// Slot counts for a task whose reqno changed at run time (staffing::counts_for_reqno).
std::vector<int> counts_for(const Requirement& r, int reqno);

class RequirementClasses {
 public:
  // Regroups the team by profile and recomputes every class. Returns, per class, whether its
  // values changed (all true on the first call).
  std::vector<char> set_team(const MissionGraph& g, const BeliefSnapshot& s);
  // Class of a task with the given current reqno. Inline: it runs once per task and decision,
  // and a task almost always has its mission reqno.
  [[nodiscard]] std::uint32_t class_of(const MissionGraph& g, std::uint32_t task, int reqno) {
    const std::uint32_t r = g.req[task];
    return keys_[r].second == reqno ? r : changed_class(r, reqno);
  }
  [[nodiscard]] const ClassInfo& info(std::uint32_t c) const { return infos_[c]; }
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  struct Profile {
    std::vector<int> caps;  // ids of the mission capabilities the robot has, sorted
    int alive{0};           // robots of this profile believed alive (self always counted)
  };
  [[nodiscard]] ClassInfo compute(const Requirement& r, int reqno) const;
  [[nodiscard]] std::uint32_t changed_class(std::uint32_t requirement, int reqno);

  const MissionGraph* g_{nullptr};
  std::vector<Profile> profiles_;
  // The team as last seen, so that a call with the same robots only recounts who is alive.
  std::vector<std::vector<std::string>> robot_caps_;
  std::uint64_t team_version_{0};  // BeliefSnapshot::team_version robot_caps_ was taken at
  std::vector<int> robot_profile_;
  int self_{-1};
  int self_profile_{-1};
  std::vector<std::pair<std::uint32_t, int>> keys_;  // class -> (requirement, reqno)
  std::unordered_map<std::uint64_t, std::uint32_t> extra_;  // (requirement, reqno) -> class
  std::vector<ClassInfo> infos_;
};

}  // namespace demir::selection::detail
