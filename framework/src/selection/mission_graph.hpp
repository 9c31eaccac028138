#pragma once
// The static part of a mission as selection needs it: CSR adjacency, a topological rank, and
// each task's requirement interned (capabilities as small ids), so the per-decision work touches
// flat arrays only. Built once per Mission and shared by every selector of that mission.
#include <demir/mission/mission.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir::selection::detail {

// A task's slots with capability names replaced by ids (sorted), and the mission's counts.
struct Requirement {
  std::vector<std::vector<int>> slot_caps;
  std::vector<int> counts;
  int reqno{0};
};

struct MissionGraph {
  const Mission* mission{nullptr};
  std::uint32_t n{0};
  std::vector<std::uint32_t> pred_off, preds, succ_off, succs;  // CSR, direct arcs
  std::vector<std::uint32_t> topo;   // Mission::topological_order()
  std::vector<std::uint32_t> rank;   // position of each task in topo
  std::vector<std::uint32_t> req;    // requirement id per task
  std::vector<Requirement> reqs;
  std::vector<double> reqcs;         // Task::reqcs per task
  std::unordered_map<std::string, int> cap_ids;  // capabilities named by some slot

  [[nodiscard]] static std::shared_ptr<const MissionGraph> build(const Mission& m);
  [[nodiscard]] bool describes(const Mission& m) const { return mission == &m && n == m.size(); }
  [[nodiscard]] std::size_t memory_bytes() const;
};

}  // namespace demir::selection::detail
