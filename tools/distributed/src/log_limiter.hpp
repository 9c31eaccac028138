#pragma once
// Rate-limited stderr for what peers make a process log (dropped frames, refused joins): a peer
// that sends garbage as fast as it can must not be able to fill the disk or drown the lines that
// matter. Within each window, the first `burst` lines are printed; the rest are counted and told
// in one summary line when the window ends (at the next note() or flush()) and at destruction.
#include <chrono>
#include <cstdint>
#include <string>

namespace demir::distributed {

class LogLimiter {
 public:
  // `who`: the prefix of every line ("demir world"); a window of `window` s.
  explicit LogLimiter(std::string who, std::size_t burst = 20, std::chrono::milliseconds window = std::chrono::seconds(10));
  ~LogLimiter();
  LogLimiter(const LogLimiter&) = delete;
  LogLimiter& operator=(const LogLimiter&) = delete;

  // Logs "<who>: <line>" if the window's burst allows it, else counts it.
  void note(const std::string& line);
  // Prints the summary of a window that has ended with lines held back.
  void flush();

  [[nodiscard]] std::uint64_t suppressed() const { return suppressed_total_; }

 private:
  void summary();

  std::string who_;
  std::size_t burst_;
  std::chrono::steady_clock::duration window_;
  std::chrono::steady_clock::time_point window_start_;
  std::size_t printed_{0};        // in this window
  std::uint64_t held_{0};         // in this window
  std::uint64_t suppressed_total_{0};
};

}  // namespace demir::distributed
