#include <demir/mission/mission.hpp>

#include <algorithm>
#include <queue>

namespace demir {

const char* to_string(TaskState s) {
  switch (s) {
    case TaskState::open: return "open";
    case TaskState::in_execution: return "in_execution";
    case TaskState::achieved: return "achieved";
  }
  return "?";
}

void Mission::add(Task task) { tasks_.push_back(std::move(task)); }

void Mission::index() {
  std::vector<InputError> errors;
  // The dense index is the position, so duplicates are reported before anything uses it.
  by_id_.clear();
  std::vector<std::size_t> position;  // by_id_ index -> position in tasks_
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (by_id_.add(tasks_[i].id)) {
      position.push_back(i);
      continue;
    }
    const auto& first = tasks_[position[static_cast<std::size_t>(by_id_.find(tasks_[i].id))]];
    errors.emplace_back(tasks_[i].where,
                        "duplicate task id '" + tasks_[i].id + "' (first declared at " + first.where.str() + ")");
  }
  // With duplicates the dense index is not the position: go through `position` until reported.
  auto at = [&](const std::string& id) {
    const int k = by_id_.find(id);
    return k < 0 ? -1 : static_cast<int>(position[static_cast<std::size_t>(k)]);
  };
  const std::size_t n = tasks_.size();
  preds_.assign(n, {});
  succs_.assign(n, {});
  std::vector<std::string> ids;
  ids.reserve(n);
  for (const auto& t : tasks_) ids.push_back(t.id);
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& d : tasks_[i].deps) {
      const int j = at(d);
      if (j < 0) {
        std::string msg = "task '" + tasks_[i].id + "' depends on unknown task '" + d + "'";
        const std::string near = nearest(d, ids);
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        errors.emplace_back(tasks_[i].where, msg);
        continue;
      }
      if (j == static_cast<int>(i)) {
        errors.emplace_back(tasks_[i].where, "dependency cycle: " + d + " -> " + d);
        continue;
      }
      if (std::find(preds_[i].begin(), preds_[i].end(), j) != preds_[i].end()) continue;
      preds_[i].push_back(j);
      succs_[j].push_back(static_cast<int>(i));
    }
  }
  if (!errors.empty()) throw InputErrors(std::move(errors));

  // Kahn's algorithm, ties by declaration order, so the order is deterministic.
  std::vector<int> indeg(n);
  for (std::size_t i = 0; i < n; ++i) indeg[i] = static_cast<int>(preds_[i].size());
  std::priority_queue<int, std::vector<int>, std::greater<>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indeg[i] == 0) ready.push(static_cast<int>(i));
  topo_.clear();
  topo_.reserve(n);
  while (!ready.empty()) {
    const int v = ready.top();
    ready.pop();
    topo_.push_back(v);
    for (int s : succs_[v])
      if (--indeg[s] == 0) ready.push(s);
  }
  if (topo_.size() == n) return;

  // A cycle remains among the tasks Kahn could not order: walk predecessors until one repeats.
  int v = -1;
  for (std::size_t i = 0; i < n; ++i)
    if (indeg[i] > 0) {
      v = static_cast<int>(i);
      break;
    }
  std::vector<int> seen_at(n, -1), walk;
  while (seen_at[v] < 0) {
    seen_at[v] = static_cast<int>(walk.size());
    walk.push_back(v);
    for (int p : preds_[v])
      if (indeg[p] > 0) {
        v = p;
        break;
      }
  }
  std::vector<int> cycle(walk.begin() + seen_at[v], walk.end());
  std::reverse(cycle.begin(), cycle.end());  // predecessor walk reversed: dependency order
  std::string text;
  for (int c : cycle) text += tasks_[c].id + " -> ";
  text += tasks_[cycle.front()].id;
  topo_.clear();
  throw InputErrors({InputError(tasks_[cycle.front()].where, "dependency cycle: " + text)});
}

}  // namespace demir
