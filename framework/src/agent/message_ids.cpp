#include <demir/agent/message_ids.hpp>

#include <algorithm>

namespace demir::agent {

void resolve(const protocol::Message& m, const IdIndex& team, const Mission& mission, MessageIds& ids) {
  ids.team = &team;
  ids.mission = &mission;
  ids.sender = team.find(m.sender);
  ids.task = ids.info = -1;
  ids.members.clear();
  ids.achieved.clear();
  const std::vector<std::string>* members = nullptr;
  std::visit(
      [&](const auto& b) {
        if constexpr (requires { b.task; })
          if (!b.task.empty()) ids.task = mission.find(b.task);
        if constexpr (requires { b.members; }) members = &b.members;
      },
      m.body);
  if (const auto* s = std::get_if<protocol::Status>(&m.body)) {
    ids.achieved.reserve(s->achieved.size());
    for (const auto& a : s->achieved) ids.achieved.push_back(mission.find(a));
    for (std::size_t i = 0; i < s->tasks.size() && !s->task.empty(); ++i)
      if (s->tasks[i].id == s->task) ids.info = static_cast<int>(i);  // the last, as a receiver read it before
    if (ids.info >= 0) members = &s->tasks[static_cast<std::size_t>(ids.info)].members;
  }
  if (!members) return;
  for (const auto& r : *members)
    if (const int k = team.find(r); k >= 0) ids.members.push_back(k);
  std::sort(ids.members.begin(), ids.members.end());
}

}  // namespace demir::agent
