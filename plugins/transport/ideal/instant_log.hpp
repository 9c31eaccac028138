#pragma once
// The lossless, delay-free radio (ideal's default, and every scheduling benchmark): each copy is
// due the instant it is sent, and only a robot off the air misses one. A message is then one
// entry in a log that every receiver reads from its own cursor, where a mailbox held one entry
// per receiver: on a team of n, each round of broadcasts cost n^2 entries, n sorts of n entries
// and n^2 copies (docs/transport.md, The instant log).
//
// Release order is the mailbox's: by send time, then sender id rank, then the sender's order.
// The log is in send order, so one sender's entries are in its order and a take only has to
// group them by rank (a counting sort: O(n + k), not O(k log k), per receiver).
#include <demir/interfaces/transport.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace demir::ideal {

class InstantLog {
 public:
  static constexpr std::int64_t kEveryone = -1;

  // `ranks`: each robot's rank in id order (index = robot index).
  void open(std::vector<std::uint32_t> ranks) {
    rank_ = std::move(ranks);
    cursor_.assign(rank_.size(), 0);
    log_.clear();
    base_ = 0;
    off_air_.assign(1, std::vector<char>(rank_.size(), 0));
    bucket_.assign(rank_.size() + 1, 0);
  }

  // Who is off the air from now on (by robot index). A change starts a new epoch: each entry
  // remembers the epoch it was sent in, so a robot misses exactly what was sent while it was off.
  void set_off_air(const std::vector<char>& off) {
    if (off != off_air_.back()) off_air_.push_back(off);
  }
  [[nodiscard]] const std::vector<char>& off_air() const { return off_air_.back(); }

  void post(double at, std::uint32_t sender, std::int64_t to, std::shared_ptr<const Envelope> message) {
    log_.push_back({at, sender, static_cast<std::uint32_t>(off_air_.size() - 1), to, std::move(message)});
  }

  // Everything for `robot` since its last take, in release order.
  std::vector<std::shared_ptr<const Envelope>> take(std::uint32_t robot) {
    std::vector<const Envelope*> view;
    take(robot, view);
    std::vector<std::shared_ptr<const Envelope>> out;
    out.reserve(view.size());
    for (std::size_t i = 0; i < view.size(); ++i) out.push_back(log_[picked_[i]].message);
    return out;
  }
  // The same as pointers, valid until the next take or clear(): entries are dropped only at a
  // take, before it reads.
  void take(std::uint32_t robot, std::vector<const Envelope*>& out) {
    trim();
    picked_.clear();
    const std::uint64_t end = base_ + log_.size();
    for (std::uint64_t k = cursor_[robot]; k < end; ++k)
      if (reaches(log_[static_cast<std::size_t>(k - base_)], robot)) picked_.push_back(static_cast<std::uint32_t>(k - base_));
    cursor_[robot] = end;
    // Group by send time (the log is in time order, so each time is one run), then by rank.
    for (std::size_t from = 0; from < picked_.size();) {
      std::size_t to = from + 1;
      while (to < picked_.size() && log_[picked_[to]].at == log_[picked_[from]].at) ++to;
      by_rank(from, to);
      from = to;
    }
    out.clear();
    out.reserve(picked_.size());
    for (const std::uint32_t i : picked_) out.push_back(log_[i].message.get());
  }

  // How many entries are still to be taken (each broadcast counts per receiver).
  [[nodiscard]] std::size_t pending() const {
    std::size_t n = 0;
    for (std::uint32_t r = 0; r < cursor_.size(); ++r)
      for (std::uint64_t k = cursor_[r]; k < base_ + log_.size(); ++k) n += reaches(log_[static_cast<std::size_t>(k - base_)], r);
    return n;
  }
  [[nodiscard]] std::optional<double> next() const {
    std::optional<double> best;
    for (std::uint32_t r = 0; r < cursor_.size(); ++r)
      for (std::uint64_t k = cursor_[r]; k < base_ + log_.size(); ++k)
        if (const auto& e = log_[static_cast<std::size_t>(k - base_)]; reaches(e, r)) {
          if (!best || e.at < *best) best = e.at;
          break;  // in time order: the first is the earliest
        }
    return best;
  }
  void clear() {
    log_.clear();
    base_ = 0;
    std::fill(cursor_.begin(), cursor_.end(), 0);
  }

 private:
  struct Entry {
    double at;
    std::uint32_t sender;
    std::uint32_t epoch;  // off-air set when sent
    std::int64_t to;      // robot index, or kEveryone
    std::shared_ptr<const Envelope> message;
  };
  [[nodiscard]] bool reaches(const Entry& e, std::uint32_t robot) const {
    if (e.to == kEveryone ? e.sender == robot : e.to != robot) return false;
    return !off_air_[e.epoch][robot];
  }
  // picked_[from, to) stably sorted by sender rank, in place: an insertion sort for a few
  // entries, else a counting sort (its O(n) pass over the ranks would cost a quiet round n^2
  // on a team of n).
  void by_rank(std::size_t from, std::size_t to) {
    const auto rank = [&](std::uint32_t i) { return rank_[log_[i].sender]; };
    if (to - from <= 16) {
      for (std::size_t i = from + 1; i < to; ++i)
        for (std::size_t j = i; j > from && rank(picked_[j - 1]) > rank(picked_[j]); --j) std::swap(picked_[j - 1], picked_[j]);
      return;
    }
    std::fill(bucket_.begin(), bucket_.end(), 0);
    for (std::size_t i = from; i < to; ++i) ++bucket_[rank(picked_[i]) + 1];
    for (std::size_t r = 1; r < bucket_.size(); ++r) bucket_[r] += bucket_[r - 1];
    sorted_.resize(to - from);
    for (std::size_t i = from; i < to; ++i) sorted_[bucket_[rank(picked_[i])]++] = picked_[i];
    std::copy(sorted_.begin(), sorted_.end(), picked_.begin() + static_cast<std::ptrdiff_t>(from));
  }
  // Entries every robot has read are dropped, in halves so that erasing stays amortised O(1).
  void trim() {
    if (log_.size() < 1024) return;
    const std::uint64_t oldest = *std::min_element(cursor_.begin(), cursor_.end());
    const auto read = static_cast<std::size_t>(oldest - base_);
    if (2 * read < log_.size()) return;
    log_.erase(log_.begin(), log_.begin() + static_cast<std::ptrdiff_t>(read));
    base_ = oldest;
  }

  std::vector<std::uint32_t> rank_;
  std::vector<std::uint64_t> cursor_;  // by robot: absolute index of the next entry to read
  std::vector<Entry> log_;
  std::uint64_t base_{0};              // absolute index of log_[0]
  std::vector<std::vector<char>> off_air_;  // by epoch, by robot index
  std::vector<std::uint32_t> picked_, bucket_, sorted_;
};

}  // namespace demir::ideal
