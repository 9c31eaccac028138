#include <demir/comms/mailbox.hpp>

#include <algorithm>

namespace demir::comms {

void Mailbox::post(const std::string& receiver, double at, std::uint64_t seq, Envelope message) {
  Box& box = boxes_[receiver];
  box.entries.push_back({at, seq, arrivals_++, std::move(message)});
  box.earliest = std::min(box.earliest, at);
  ++pending_;
}

std::vector<Envelope> Mailbox::take(const std::string& robot, double now) {
  std::vector<Envelope> out;
  const auto it = boxes_.find(robot);
  if (it == boxes_.end() || it->second.earliest > now) return out;
  Box& box = it->second;
  due_.clear();
  std::size_t kept = 0;
  double earliest = std::numeric_limits<double>::infinity();
  for (auto& e : box.entries) {
    if (e.at <= now) {
      due_.push_back(std::move(e));
    } else {
      earliest = std::min(earliest, e.at);
      if (&box.entries[kept] != &e) box.entries[kept] = std::move(e);
      ++kept;
    }
  }
  box.entries.resize(kept);
  box.earliest = earliest;
  std::sort(due_.begin(), due_.end(), [](const Entry& a, const Entry& b) {
    if (a.at != b.at) return a.at < b.at;
    if (const int c = a.message.from.compare(b.message.from); c != 0) return c < 0;
    if (a.seq != b.seq) return a.seq < b.seq;
    return a.arrival < b.arrival;
  });
  out.reserve(due_.size());
  for (auto& e : due_) out.push_back(std::move(e.message));
  pending_ -= out.size();
  return out;
}

std::optional<double> Mailbox::next() const {
  std::optional<double> best;
  for (const auto& [robot, box] : boxes_)
    if (!box.entries.empty() && (!best || box.earliest < *best)) best = box.earliest;
  return best;
}

std::size_t Mailbox::clear() {
  const std::size_t n = pending_;
  boxes_.clear();
  pending_ = 0;
  return n;
}

}  // namespace demir::comms
