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
  const auto* s = std::get_if<protocol::Status>(&m.body);
  if (!s) return;
  ids.achieved.reserve(s->achieved.size());
  for (const auto& a : s->achieved) ids.achieved.push_back(mission.find(a));
  if (s->task.empty()) return;
  ids.task = mission.find(s->task);
  for (std::size_t i = 0; i < s->tasks.size(); ++i)
    if (s->tasks[i].id == s->task) ids.info = static_cast<int>(i);  // the last, as a receiver read it before
  if (ids.info < 0) return;
  for (const auto& r : s->tasks[static_cast<std::size_t>(ids.info)].members)
    if (const int k = team.find(r); k >= 0) ids.members.push_back(k);
  std::sort(ids.members.begin(), ids.members.end());
}

}  // namespace demir::agent
