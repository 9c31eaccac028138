#include "mission_graph.hpp"

#include <algorithm>

namespace demir::selection::detail {

namespace {

template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

void to_csr(const std::vector<std::vector<int>>& lists, std::vector<std::uint32_t>& off,
            std::vector<std::uint32_t>& flat) {
  off.assign(lists.size() + 1, 0);
  std::size_t total = 0;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    off[i] = static_cast<std::uint32_t>(total);
    total += lists[i].size();
  }
  off[lists.size()] = static_cast<std::uint32_t>(total);
  flat.clear();
  flat.reserve(total);
  for (const auto& l : lists)
    for (int v : l) flat.push_back(static_cast<std::uint32_t>(v));
}

}  // namespace

std::shared_ptr<const MissionGraph> MissionGraph::build(const Mission& m) {
  auto g = std::make_shared<MissionGraph>();
  g->mission = &m;
  g->n = static_cast<std::uint32_t>(m.size());
  if (m.predecessors().size() != m.size() || m.topological_order().size() != m.size())
    throw InputError("selection: the mission is not indexed (call Mission::index() first)");
  to_csr(m.predecessors(), g->pred_off, g->preds);
  to_csr(m.successors(), g->succ_off, g->succs);
  g->topo.assign(m.topological_order().begin(), m.topological_order().end());
  g->rank.assign(g->n, 0);
  for (std::uint32_t k = 0; k < g->n; ++k) g->rank[g->topo[k]] = k;

  // Capability ids in order of first appearance; requirements interned by their printed form.
  std::unordered_map<std::string, int> req_ids;
  g->req.assign(g->n, 0);
  g->reqcs.assign(g->n, 0.0);
  std::string key;
  for (std::uint32_t i = 0; i < g->n; ++i) {
    const Task& t = m.tasks()[i];
    if (!(t.reqcs >= 0.0)) throw InputError(t.where, "task '" + t.id + "': reqcs must be >= 0");
    g->reqcs[i] = t.reqcs;
    Requirement r;
    key.clear();
    for (const Slot& s : t.slots) {
      if (s.count < 0) throw InputError(t.where, "task '" + t.id + "': a slot count must be >= 0");
      std::vector<int> caps;
      for (const auto& c : s.capabilities) {
        const auto [it, fresh] = g->cap_ids.emplace(c, static_cast<int>(g->cap_ids.size()));
        caps.push_back(it->second);
      }
      std::sort(caps.begin(), caps.end());
      caps.erase(std::unique(caps.begin(), caps.end()), caps.end());
      for (int c : caps) key += std::to_string(c) + ",";
      key += ":" + std::to_string(s.count) + ";";
      r.slot_caps.push_back(std::move(caps));
      r.counts.push_back(s.count);
      r.reqno += s.count;
    }
    const auto [it, fresh] = req_ids.emplace(key, static_cast<int>(g->reqs.size()));
    if (fresh) g->reqs.push_back(std::move(r));
    g->req[i] = static_cast<std::uint32_t>(it->second);
  }
  return g;
}

std::size_t MissionGraph::memory_bytes() const {
  std::size_t b = sizeof(*this) + bytes(pred_off) + bytes(preds) + bytes(succ_off) + bytes(succs) +
                  bytes(topo) + bytes(rank) + bytes(req) + bytes(reqcs);
  for (const auto& r : reqs) {
    b += sizeof(r) + bytes(r.counts) + bytes(r.slot_caps);
    for (const auto& s : r.slot_caps) b += bytes(s);
  }
  for (const auto& [k, v] : cap_ids) b += sizeof(v) + sizeof(k) + k.capacity() + 2 * sizeof(void*);
  return b;
}

}  // namespace demir::selection::detail
