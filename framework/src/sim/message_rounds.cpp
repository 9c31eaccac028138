#include "message_rounds.hpp"

namespace demir::sim {

MessageRounds::MessageRounds(std::vector<std::unique_ptr<AgentEndpoint>>& agents, const std::vector<std::string>& ids,
                             Transport& transport, const WorldModel& world, DecodeCache& decoded, int max_rounds)
    : agents_(agents), ids_(ids), transport_(transport), world_(world), decoded_(decoded), max_rounds_(max_rounds) {}

std::vector<RobotCommand> MessageRounds::run(double now, double dt, const std::vector<char>& dead, const Flush& flush,
                                             std::uint64_t& refused) {
  agent::Outbox out;
  decoded_.clear();
  std::vector<RobotCommand> commands(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    if (dead[i]) continue;
    commands[i] = agents_[i]->step(now, dt, world_.robot(ids_[i]), out);
    flush(i, out);
  }
  for (int round = 0, restep = 0; round < max_rounds_; ++round) {
    bool delivered = false;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      transport_.receive_view(ids_[i], envelopes_, held_);
      if (dead[i] || envelopes_.empty()) continue;
      inbox_.clear();
      for (const auto* e : envelopes_) {
        if (const auto d = decoded_.decode(e->payload); d.message) inbox_.push_back(d);
        else ++refused;
      }
      delivered = true;
      agents_[i]->receive(now, inbox_, out);
      flush(i, out);
    }
    if (delivered) continue;
    bool said = false;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      if (dead[i]) continue;
      agents_[i]->quiet(now, out);
      said = flush(i, out) || said;
    }
    if (said) continue;
    bool stepped = false;
    for (std::size_t i = 0; i < agents_.size() && restep < max_rounds_; ++i) {
      if (dead[i] || !agents_[i]->wants_step()) continue;
      commands[i] = agents_[i]->step(now, dt, world_.robot(ids_[i]), out);
      flush(i, out);
      stepped = true;
    }
    if (!stepped) break;
    ++restep;
  }
  return commands;
}

}  // namespace demir::sim
