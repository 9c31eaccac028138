#include <demir/staffing/reqno_rule.hpp>

#include <algorithm>
#include <numeric>

namespace demir::staffing {

std::vector<int> counts_for_reqno(std::vector<int> counts, const std::vector<std::size_t>& generality, int reqno) {
  if (counts.empty()) return counts;
  // Slots from the most general (fewest capabilities) on; stable, so the first of equals leads.
  std::vector<std::size_t> order(counts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return generality[a] < generality[b]; });
  int delta = reqno - std::accumulate(counts.begin(), counts.end(), 0);
  if (delta > 0) counts[order.front()] += delta;
  for (std::size_t i = 0; delta < 0 && i < order.size(); ++i) {
    int& c = counts[order[i]];
    const int take = std::min(c, -delta);
    c -= take;
    delta += take;
  }
  return counts;
}

std::vector<Slot> slots_for_reqno(std::vector<Slot> slots, int reqno) {
  std::vector<int> counts;
  std::vector<std::size_t> generality;
  for (const Slot& s : slots) {
    counts.push_back(s.count);
    generality.push_back(s.capabilities.size());
  }
  counts = counts_for_reqno(std::move(counts), generality, reqno);
  for (std::size_t k = 0; k < slots.size(); ++k) slots[k].count = counts[k];
  return slots;
}

}  // namespace demir::staffing
