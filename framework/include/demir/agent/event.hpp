#pragma once
// One line of events.jsonl (docs/events.md) as an agent or the runner reports it. Agents emit
// events about their own decisions; the runner adds robot failures and the mission's end.
#include <optional>
#include <string>
#include <vector>

namespace demir::agent {

struct Event {
  double t{0.0};
  std::string type{};                 // auction_opened, bid, awarded, task_started, ...
  std::string task{};                 // "" when the type has none
  std::vector<std::string> robots{};
  std::optional<double> cost{};       // auction_opened, bid
  std::optional<int> reqno{};         // auction_opened, reqno_changed
  std::optional<int> previous{};      // reqno_changed
  std::string auctioneer{};           // bid, awarded
  std::string reason{};               // auction_cancelled, task_stopped, task_failed, mission_end
  std::string for_task{};             // yielded: the task it left for
  std::string by{};                   // robot_presumed_failed: who presumed it
  std::optional<bool> achieved{};     // mission_end
};

}  // namespace demir::agent
