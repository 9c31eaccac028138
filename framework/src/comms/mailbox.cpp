#include <demir/comms/mailbox.hpp>

#include <algorithm>

namespace demir::comms {

bool Mailbox::before(const Entry& a, const Entry& b) {
  if (a.at != b.at) return a.at < b.at;
  if (a.rank != b.rank) return a.rank < b.rank;
  if (a.rank == kByName)
    if (const int c = a.message->from.compare(b.message->from); c != 0) return c < 0;
  if (a.seq != b.seq) return a.seq < b.seq;
  return a.arrival < b.arrival;
}

void Mailbox::post(Box& box, Entry entry) {
  box.entries.push_back(std::move(entry));
  const std::size_t n = box.entries.size();
  if (box.sorted && n > 1 && before(box.entries[n - 1], box.entries[n - 2])) box.sorted = false;
  box.earliest = std::min(box.earliest, box.entries.back().at);
  ++pending_;
}

void Mailbox::post(const std::string& receiver, double at, std::uint64_t seq, Envelope message) {
  post(boxes_[receiver], Entry{at, kByName, seq, arrivals_++, std::make_shared<const Envelope>(std::move(message))});
}

void Mailbox::post(std::uint32_t receiver, double at, std::uint64_t seq, std::uint32_t sender_rank, Envelope message) {
  post(receiver, at, seq, sender_rank, std::make_shared<const Envelope>(std::move(message)));
}

void Mailbox::post(std::uint32_t receiver, double at, std::uint64_t seq, std::uint32_t sender_rank,
                   std::shared_ptr<const Envelope> message) {
  if (receiver >= indexed_.size()) indexed_.resize(receiver + 1);
  post(indexed_[receiver], Entry{at, sender_rank, seq, arrivals_++, std::move(message)});
}

std::vector<Envelope> Mailbox::take(const std::string& robot, double now) {
  const auto it = boxes_.find(robot);
  if (it == boxes_.end()) return {};
  return take(it->second, now);
}

std::vector<Envelope> Mailbox::take(std::uint32_t receiver, double now) {
  if (receiver >= indexed_.size()) return {};
  return take(indexed_[receiver], now);
}

std::size_t Mailbox::due(Box& box, double now) {
  if (box.earliest > now) return 0;
  if (!box.sorted) {
    std::sort(box.entries.begin(), box.entries.end(), before);
    box.sorted = true;
  }
  // Sorted by time first, so what is due is a prefix.
  std::size_t due = 0;
  while (due < box.entries.size() && box.entries[due].at <= now) ++due;
  return due;
}

std::vector<std::shared_ptr<const Envelope>> Mailbox::take_shared(Box& box, double now) {
  std::vector<std::shared_ptr<const Envelope>> out;
  const std::size_t due = this->due(box, now);
  if (due == 0) return out;
  out.reserve(due);
  for (std::size_t i = 0; i < due; ++i) out.push_back(std::move(box.entries[i].message));
  box.entries.erase(box.entries.begin(), box.entries.begin() + static_cast<std::ptrdiff_t>(due));
  box.earliest = box.entries.empty() ? std::numeric_limits<double>::infinity() : box.entries.front().at;
  pending_ -= due;
  return out;
}

std::vector<std::shared_ptr<const Envelope>> Mailbox::take_shared(std::uint32_t receiver, double now) {
  if (receiver >= indexed_.size()) return {};
  return take_shared(indexed_[receiver], now);
}

std::vector<Envelope> Mailbox::take(Box& box, double now) {
  std::vector<Envelope> out;
  for (const auto& e : take_shared(box, now)) out.push_back(*e);
  return out;
}

std::optional<double> Mailbox::next() const {
  std::optional<double> best;
  for (const auto& [robot, box] : boxes_)
    if (!box.entries.empty() && (!best || box.earliest < *best)) best = box.earliest;
  for (const auto& box : indexed_)
    if (!box.entries.empty() && (!best || box.earliest < *best)) best = box.earliest;
  return best;
}

std::size_t Mailbox::clear() {
  const std::size_t n = pending_;
  boxes_.clear();
  indexed_.clear();
  pending_ = 0;
  return n;
}

}  // namespace demir::comms
