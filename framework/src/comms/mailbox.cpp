#include <demir/comms/mailbox.hpp>

namespace demir::comms {

void Mailbox::post(const std::string& receiver, double at, std::uint64_t seq, Envelope message) {
  auto& box = boxes_[receiver];
  Key key{at, message.from, seq, arrivals_++};
  box.emplace(std::move(key), std::move(message));
  ++pending_;
}

std::vector<Envelope> Mailbox::take(const std::string& robot, double now) {
  std::vector<Envelope> out;
  const auto it = boxes_.find(robot);
  if (it == boxes_.end()) return out;
  auto& box = it->second;
  auto end = box.begin();
  while (end != box.end() && std::get<0>(end->first) <= now) {
    out.push_back(std::move(end->second));
    ++end;
  }
  box.erase(box.begin(), end);
  pending_ -= out.size();
  return out;
}

std::optional<double> Mailbox::next() const {
  std::optional<double> best;
  for (const auto& [robot, box] : boxes_)
    if (!box.empty() && (!best || std::get<0>(box.begin()->first) < *best)) best = std::get<0>(box.begin()->first);
  return best;
}

std::size_t Mailbox::clear() {
  const std::size_t n = pending_;
  boxes_.clear();
  pending_ = 0;
  return n;
}

}  // namespace demir::comms
