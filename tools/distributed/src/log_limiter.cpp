#include "log_limiter.hpp"

#include <cstdio>

namespace demir::distributed {

using Clock = std::chrono::steady_clock;

LogLimiter::LogLimiter(std::string who, std::size_t burst, std::chrono::milliseconds window)
    : who_(std::move(who)), burst_(burst), window_(window), window_start_(Clock::now()) {}

LogLimiter::~LogLimiter() { summary(); }

void LogLimiter::summary() {
  if (held_ == 0) return;
  const double s = std::chrono::duration<double>(Clock::now() - window_start_).count();
  std::fprintf(stderr, "%s: %llu more lines about peers in the last %.0f s not shown (%llu in all so far)\n", who_.c_str(),
               static_cast<unsigned long long>(held_), s, static_cast<unsigned long long>(suppressed_total_));
  held_ = 0;
}

void LogLimiter::flush() {
  const auto now = Clock::now();
  if (now - window_start_ < window_) return;
  summary();
  window_start_ = now;
  printed_ = 0;
}

void LogLimiter::note(const std::string& line) {
  flush();
  if (printed_ < burst_) {
    ++printed_;
    std::fprintf(stderr, "%s: %s\n", who_.c_str(), line.c_str());
    return;
  }
  ++held_;
  ++suppressed_total_;
}

}  // namespace demir::distributed
