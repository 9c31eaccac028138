#pragma once
// A message's ids as dense indices of one team and one mission, worked out once per message.
// A broadcast reaches every robot, and each robot looked the same strings up again (sender,
// task, coalition, a Status's achieved list): on a j30 team that was an eighth of a run
// (docs/performance.md). The runner resolves each decoded message once for the agents of its
// process, which share the team's index and the mission; an agent given no ids, or ids of
// another team or mission, resolves the message itself.
#include <demir/core/export.hpp>
#include <demir/core/id_index.hpp>
#include <demir/mission/mission.hpp>
#include <demir/protocol/message.hpp>

#include <vector>

namespace demir::agent {

struct MessageIds {
  const IdIndex* team{nullptr};
  const Mission* mission{nullptr};
  int sender{-1};  // -1: not of the team
  int task{-1};    // the body's task (a Status: the sender's); -1: none, or not of the mission
  // The body's members (a Status: of the entry in its `tasks` about its task), sorted, without
  // ids not of the team; and a Status's entry about its task (-1: none) and achieved list
  // entry by entry (-1: not of the mission).
  std::vector<int> members;
  int info{-1};
  std::vector<int> achieved;

  [[nodiscard]] bool of(const IdIndex& t, const Mission& m) const { return team == &t && mission == &m; }
};

// Overwrites `ids` (reusing its vectors' capacity).
DEMIR_API void resolve(const protocol::Message& m, const IdIndex& team, const Mission& mission, MessageIds& ids);

// One message of a round as an agent receives it; `ids` may be null.
struct Delivery {
  const protocol::Message* message{nullptr};
  const MessageIds* ids{nullptr};
};

}  // namespace demir::agent
