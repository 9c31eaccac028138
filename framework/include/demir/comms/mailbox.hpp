#pragma once
// Messages scheduled for delivery, per receiver, released once simulated time reaches them.
// Order: by delivery time, then sender id, then the sender's sequence number, so one sender's
// messages keep their order and ties between senders break the same way on every run.
#include <demir/core/export.hpp>
#include <demir/interfaces/transport.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir::comms {

class DEMIR_API Mailbox {
 public:
  // `message.to` stays as sent ("" for a broadcast), so the receiver can tell the two apart.
  void post(const std::string& receiver, double at, std::uint64_t seq, Envelope message);
  // Messages for `robot` due by `now`, removed from the box.
  std::vector<Envelope> take(const std::string& robot, double now);
  // The same by receiver index, for a transport that interned its robots: `sender_rank` must
  // order senders as their ids do (rank by sorted id), so the release order is the same. A
  // mailbox is used through one of the two APIs, not both.
  void post(std::uint32_t receiver, double at, std::uint64_t seq, std::uint32_t sender_rank, Envelope message);
  // The same for one envelope posted to many receivers (a broadcast): they share it.
  void post(std::uint32_t receiver, double at, std::uint64_t seq, std::uint32_t sender_rank,
            std::shared_ptr<const Envelope> message);
  std::vector<Envelope> take(std::uint32_t receiver, double now);
  // take() without copying the envelopes out (Transport::receive_shared).
  std::vector<std::shared_ptr<const Envelope>> take_shared(std::uint32_t receiver, double now);

  [[nodiscard]] std::optional<double> next() const;  // earliest pending time
  [[nodiscard]] std::size_t pending() const { return pending_; }
  std::size_t clear();  // drops everything, returns how many

 private:
  static constexpr std::uint32_t kByName = std::numeric_limits<std::uint32_t>::max();
  struct Entry {
    double at;
    std::uint32_t rank;  // sender rank, or kByName: order by the sender's id
    std::uint64_t seq;
    std::uint64_t arrival;  // separates the two copies of a duplicate
    std::shared_ptr<const Envelope> message;  // shared by a broadcast's receivers
  };
  struct Box {
    std::vector<Entry> entries;  // in release order when `sorted`; then the due ones are a prefix
    bool sorted{true};           // messages usually arrive in order, so sorting is usually skipped
    double earliest{std::numeric_limits<double>::infinity()};
  };
  static bool before(const Entry& a, const Entry& b);
  void post(Box& box, Entry entry);
  std::vector<Envelope> take(Box& box, double now);
  std::vector<std::shared_ptr<const Envelope>> take_shared(Box& box, double now);
  std::size_t due(Box& box, double now);  // sorts the box; how many entries are due
  std::unordered_map<std::string, Box> boxes_;
  std::vector<Box> indexed_;
  std::uint64_t arrivals_{0};
  std::size_t pending_{0};
};

}  // namespace demir::comms
