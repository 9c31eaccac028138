#pragma once
// One simulated instant of the team: every live agent steps; then message rounds until nothing
// is receivable, quiet calls (deadline-0 auctions close, agents decide on the news) until nobody
// says more, and a second step at the same instant for a robot that committed during the rounds
// (so a coalition formed now starts now), then the rounds go on (docs/allocation.md, The runner).
#include "decode_cache.hpp"

#include <demir/interfaces/transport.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/sim/agent_endpoint.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace demir::sim {

class MessageRounds {
 public:
  // What an agent said goes out through `flush` (its events logged, its messages sent); it
  // returns whether any message went.
  using Flush = std::function<bool(std::size_t agent, agent::Outbox& out)>;
  MessageRounds(std::vector<std::unique_ptr<AgentEndpoint>>& agents, const std::vector<std::string>& ids,
                Transport& transport, const WorldModel& world, DecodeCache& decoded, int max_rounds);
  // The instant `now`; `dead` by agent index. Returns each agent's command for the world's next
  // step (idle for the dead). Payloads the codec refuses are counted in `refused`.
  std::vector<RobotCommand> run(double now, double dt, const std::vector<char>& dead, const Flush& flush,
                                std::uint64_t& refused);

 private:
  std::vector<std::unique_ptr<AgentEndpoint>>& agents_;
  const std::vector<std::string>& ids_;
  Transport& transport_;
  const WorldModel& world_;
  DecodeCache& decoded_;
  int max_rounds_;
  agent::Inbox inbox_;
  std::vector<const Envelope*> envelopes_;  // a round's, as the transport holds them
  std::vector<std::shared_ptr<const Envelope>> held_;
};

}  // namespace demir::sim
