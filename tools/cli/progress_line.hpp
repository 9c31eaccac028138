#pragma once
// A progress line on stderr for commands that run many simulations. On a terminal it is
// redrawn in place (at most every 0.2 s); otherwise (CI logs, a pipe) a full line is printed
// every few seconds, so a log shows progress without one line per run.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace demir::cli {

class ProgressLine {
 public:
  explicit ProgressLine(double log_period_s = 5.0)
      : tty_(isatty(STDERR_FILENO) != 0), period_(tty_ ? 0.2 : log_period_s), last_(Clock::now()) {}

  // `text` is the whole line; `final` forces it out (and ends a redrawn line).
  void show(const std::string& text, bool final = false) {
    const auto now = Clock::now();
    if (!final && std::chrono::duration<double>(now - last_).count() < period_) return;
    last_ = now;
    if (tty_)
      std::fprintf(stderr, "\r%s\033[K%s", text.c_str(), final ? "\n" : "");
    else
      std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool tty_;
  double period_;
  Clock::time_point last_;
};

}  // namespace demir::cli
