#include <demir/comms/mailbox.hpp>

#include <algorithm>

namespace demir::comms {

bool Mailbox::before(const Entry& a, const Entry& b) {
  if (a.at != b.at) return a.at < b.at;
  if (const int c = a.message.from.compare(b.message.from); c != 0) return c < 0;
  if (a.seq != b.seq) return a.seq < b.seq;
  return a.arrival < b.arrival;
}

void Mailbox::post(const std::string& receiver, double at, std::uint64_t seq, Envelope message) {
  Box& box = boxes_[receiver];
  box.entries.push_back({at, seq, arrivals_++, std::move(message)});
  const std::size_t n = box.entries.size();
  if (box.sorted && n > 1 && before(box.entries[n - 1], box.entries[n - 2])) box.sorted = false;
  box.earliest = std::min(box.earliest, at);
  ++pending_;
}

std::vector<Envelope> Mailbox::take(const std::string& robot, double now) {
  std::vector<Envelope> out;
  const auto it = boxes_.find(robot);
  if (it == boxes_.end() || it->second.earliest > now) return out;
  Box& box = it->second;
  if (!box.sorted) {
    std::sort(box.entries.begin(), box.entries.end(), before);
    box.sorted = true;
  }
  // Sorted by time first, so what is due is a prefix.
  std::size_t due = 0;
  while (due < box.entries.size() && box.entries[due].at <= now) ++due;
  out.reserve(due);
  for (std::size_t i = 0; i < due; ++i) out.push_back(std::move(box.entries[i].message));
  box.entries.erase(box.entries.begin(), box.entries.begin() + static_cast<std::ptrdiff_t>(due));
  box.earliest = box.entries.empty() ? std::numeric_limits<double>::infinity() : box.entries.front().at;
  pending_ -= due;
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
