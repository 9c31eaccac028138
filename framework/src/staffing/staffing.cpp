#include <demir/staffing/staffing.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/push_relabel_max_flow.hpp>

#include <algorithm>
#include <bit>
#include <numeric>
#include <utility>

namespace demir::staffing {

namespace {

struct Groups {
  std::vector<SlotRow> rows;
  std::vector<int> sizes;
};

// Robots with equal rows are interchangeable: one group each, in the order rows first appear.
Groups group(const std::vector<SlotRow>& robots) {
  Groups g;
  for (const SlotRow r : robots) {
    const auto it = std::find(g.rows.begin(), g.rows.end(), r);
    if (it != g.rows.end()) {
      ++g.sizes[static_cast<std::size_t>(it - g.rows.begin())];
    } else {
      g.rows.push_back(r);
      g.sizes.push_back(1);
    }
  }
  return g;
}

SlotRow open_slots(const std::vector<int>& counts) {
  SlotRow open = 0;
  for (std::size_t k = 0; k < counts.size() && k < kMaxSlots; ++k)
    if (counts[k] > 0) open |= slot_bit(k);
  return open;
}

// The max flow source -> group (size) -> slot (count) -> sink. flows, when given, receives
// per group the robots it sends to each slot (flows[g * S + k]).
int max_flow(const std::vector<int>& counts, const std::vector<SlotRow>& rows, const std::vector<int>& sizes,
             std::vector<int>* flows) {
  const std::size_t S = std::min(counts.size(), kMaxSlots), G = rows.size();
  const SlotRow open = open_slots(counts);
  if (flows) flows->assign(G * S, 0);
  // Rows that fit one slot at most (the common case: single-capability robots, or one slot)
  // do not compete across slots, and the flow is a sum of minima; only versatile robots need
  // the graph.
  bool separable = true;
  for (const SlotRow r : rows) separable &= std::popcount(r & open) <= 1;
  if (separable) {
    int filled = 0;
    for (std::size_t k = 0; k < S; ++k) {
      int left = counts[k];
      for (std::size_t g = 0; g < G && left > 0; ++g) {
        if (!(rows[g] & open & slot_bit(k))) continue;
        const int take = std::min(left, sizes[g]);
        left -= take;
        filled += take;
        if (flows) (*flows)[g * S + k] = take;
      }
    }
    return filled;
  }

  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  using Graph = boost::adjacency_list<
      boost::vecS, boost::vecS, boost::directedS, boost::no_property,
      boost::property<boost::edge_capacity_t, long,
                      boost::property<boost::edge_residual_capacity_t, long,
                                      boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;
  Graph graph(G + S + 2);
  const std::size_t src = G + S, dst = G + S + 1;
  auto capacity = boost::get(boost::edge_capacity, graph);
  auto residual = boost::get(boost::edge_residual_capacity, graph);
  auto reverse = boost::get(boost::edge_reverse, graph);
  auto arc = [&](std::size_t u, std::size_t v, long c) {
    const auto e = boost::add_edge(u, v, graph).first;
    const auto back = boost::add_edge(v, u, graph).first;
    capacity[e] = c;
    capacity[back] = 0;
    reverse[e] = back;
    reverse[back] = e;
    return e;
  };
  std::vector<std::pair<std::size_t, Traits::edge_descriptor>> group_slot;  // (g * S + k, edge)
  for (std::size_t g = 0; g < G; ++g) {
    arc(src, g, sizes[g]);
    for (std::size_t k = 0; k < S; ++k)
      if (rows[g] & open & slot_bit(k)) group_slot.emplace_back(g * S + k, arc(g, G + k, sizes[g]));
  }
  for (std::size_t k = 0; k < S; ++k)
    if (counts[k] > 0) arc(G + k, dst, counts[k]);
  const long flow = boost::push_relabel_max_flow(graph, src, dst);
  if (flows)
    for (const auto& [at, e] : group_slot) (*flows)[at] = static_cast<int>(capacity[e] - residual[e]);
  return static_cast<int>(flow);
}

int places(const std::vector<int>& counts) {
  int n = 0;
  for (const int c : counts) n += std::max(c, 0);
  return n;
}

}  // namespace

int max_filled(const std::vector<int>& counts, const std::vector<SlotRow>& rows, const std::vector<int>& sizes) {
  return max_flow(counts, rows, sizes, nullptr);
}

int max_filled(const std::vector<int>& counts, const std::vector<SlotRow>& robots) {
  const Groups g = group(robots);
  return max_flow(counts, g.rows, g.sizes, nullptr);
}

bool can_fill(const std::vector<int>& counts, const std::vector<SlotRow>& robots) {
  return max_filled(counts, robots) == places(counts);
}

Assignment assign(const std::vector<int>& counts, const std::vector<SlotRow>& robots) {
  const Groups g = group(robots);
  std::vector<int> flows;
  Assignment a;
  a.places = places(counts);
  a.filled = max_flow(counts, g.rows, g.sizes, &flows);
  a.slot_of.assign(robots.size(), -1);
  const std::size_t S = std::min(counts.size(), kMaxSlots);
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const auto gi = static_cast<std::size_t>(std::find(g.rows.begin(), g.rows.end(), robots[r]) - g.rows.begin());
    for (std::size_t k = 0; k < S; ++k)
      if (int& left = flows[gi * S + k]; left > 0) {
        --left;
        a.slot_of[r] = static_cast<int>(k);
        break;
      }
  }
  return a;
}

std::optional<std::vector<std::size_t>> choose(const std::vector<int>& counts, const std::vector<SlotRow>& keep,
                                               const std::vector<SlotRow>& ranked) {
  const int need = places(counts);
  const SlotRow open = open_slots(counts);
  std::vector<SlotRow> taken;
  // Independence test of the matroid: can everyone taken, and r, all be placed together?
  auto fits_with = [&](SlotRow r) {
    if (!(r & open)) return false;
    taken.push_back(r);
    if (max_filled(counts, taken) == static_cast<int>(taken.size())) return true;
    taken.pop_back();
    return false;
  };
  for (const SlotRow k : keep)
    if (static_cast<int>(taken.size()) < need) (void)fits_with(k);
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < ranked.size() && static_cast<int>(taken.size()) < need; ++i)
    if (fits_with(ranked[i])) chosen.push_back(i);
  if (static_cast<int>(taken.size()) < need) return std::nullopt;
  return chosen;
}

}  // namespace demir::staffing
