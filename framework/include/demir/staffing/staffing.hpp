#pragma once
// Staffing: can these robots fill these slots, and which slot does each take. The one answer
// every part asks for: validation (can the team ever do a task), the runner's stop rule (can
// the robots still alive), the agents' auctions, joins and awards (which bidders make the
// coalition) and the selection's requirement classes (is a task executable).
//
// A robot fills at most one place and a slot takes at most its count, so this is a bipartite
// b-matching, solved as a maximum flow (Boost.Graph) from robot groups to slots. Robots enter
// as *rows*: bit k of a robot's row is set iff it can fill slot k (the caller's capability
// rule decides that, on whatever representation it holds). Robots with equal rows are
// interchangeable, so they are grouped and the flow graph has one node per distinct row.
#include <demir/core/export.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace demir::staffing {

// Which slots of a task one robot can fill: bit k for slot k.
using SlotRow = std::uint64_t;
// The most slots a task may have (one bit of a SlotRow each); validation refuses more.
inline constexpr std::size_t kMaxSlots = 64;

[[nodiscard]] constexpr SlotRow slot_bit(std::size_t slot) { return SlotRow{1} << slot; }

// Robots matched to places: how many of the places were filled, and the slot each robot took.
struct Assignment {
  int filled{0};
  int places{0};             // the sum of the slot counts
  std::vector<int> slot_of;  // per robot given, in their order: its slot, or -1 (not placed)

  [[nodiscard]] bool complete() const { return filled == places; }
};

// The most places robots with these rows fill in slots with these counts (counts[k] >= 0).
[[nodiscard]] DEMIR_API int max_filled(const std::vector<int>& counts, const std::vector<SlotRow>& robots);
// The same for groups of interchangeable robots: sizes[g] robots, each with row rows[g].
[[nodiscard]] DEMIR_API int max_filled(const std::vector<int>& counts, const std::vector<SlotRow>& rows,
                                       const std::vector<int>& sizes);
// Whether the robots can fill every place.
[[nodiscard]] DEMIR_API bool can_fill(const std::vector<int>& counts, const std::vector<SlotRow>& robots);
// A maximum assignment: which slot each robot takes.
[[nodiscard]] DEMIR_API Assignment assign(const std::vector<int>& counts, const std::vector<SlotRow>& robots);

// The coalition an auctioneer picks. `keep` (the members a coalition already has) hold their
// places first: as many of them as can be placed together, in their order; a kept robot left
// without a place stays in the coalition as an extra. Then the candidates, best first: each is
// taken iff it can be placed together with everyone taken so far. That is the greedy algorithm
// on a transversal matroid, so the result is the best complete choice in rank order (no
// cheaper candidate could replace a chosen one), whatever the slots' order or how versatile a
// robot is. Returns the positions in `ranked` of the candidates taken, ascending, or nullopt
// when the places cannot all be filled.
[[nodiscard]] DEMIR_API std::optional<std::vector<std::size_t>> choose(const std::vector<int>& counts,
                                                                      const std::vector<SlotRow>& keep,
                                                                      const std::vector<SlotRow>& ranked);

}  // namespace demir::staffing
