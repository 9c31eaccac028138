#include "event_log.hpp"

#include <demir/sim/runner.hpp>

namespace demir::sim {

std::optional<std::string> EventLog::keep(const agent::Event& e) {
  std::string line = to_json_line(e);
  const double size = static_cast<double>(line.size()) + 1;
  if (e.type != "mission_end" && (dropped_ > 0 || bytes_ + size > limit_)) {
    ++dropped_;
    return std::nullopt;
  }
  bytes_ += size;
  return line;
}

}  // namespace demir::sim
