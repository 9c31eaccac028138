#pragma once
// Messages scheduled for delivery, per receiver, released once simulated time reaches them.
// Order: by delivery time, then sender id, then the sender's sequence number, so one sender's
// messages keep their order and ties between senders break the same way on every run.
#include <demir/core/export.hpp>
#include <demir/interfaces/transport.hpp>

#include <cstdint>
#include <limits>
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
  [[nodiscard]] std::optional<double> next() const;  // earliest pending time
  [[nodiscard]] std::size_t pending() const { return pending_; }
  std::size_t clear();  // drops everything, returns how many

 private:
  struct Entry {
    double at;
    std::uint64_t seq;
    std::uint64_t arrival;  // separates the two copies of a duplicate
    Envelope message;
  };
  struct Box {
    std::vector<Entry> entries;  // in release order when `sorted`; then the due ones are a prefix
    bool sorted{true};           // messages usually arrive in order, so sorting is usually skipped
    double earliest{std::numeric_limits<double>::infinity()};
  };
  static bool before(const Entry& a, const Entry& b);
  std::unordered_map<std::string, Box> boxes_;
  std::uint64_t arrivals_{0};
  std::size_t pending_{0};
};

}  // namespace demir::comms
