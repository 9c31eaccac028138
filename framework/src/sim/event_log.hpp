#pragma once
// The event log's bound (config max_event_log_mb): past it nothing more is kept, written or held
// in memory, and the run stops at the end of the tick; mission_end is always kept.
#include <demir/agent/event.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace demir::sim {

class EventLog {
 public:
  explicit EventLog(double limit_mb) : limit_(limit_mb * 1e6) {}
  // The events.jsonl line of `e` when the log keeps it; nullopt when it is dropped (counted).
  [[nodiscard]] std::optional<std::string> keep(const agent::Event& e);
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  double limit_;
  double bytes_{0};
  std::uint64_t dropped_{0};
};

}  // namespace demir::sim
