#pragma once
// The progress line of one run (demir run, demir world): simulated time, tasks, messages, redrawn
// in place on a terminal; nothing when stderr is not one (a log would fill with redraws).
#include <demir/sim/runner.hpp>

#include <unistd.h>

#include <cstdio>
#include <functional>

namespace demir::cli {

inline std::function<void(const demir::sim::RunProgress&)> run_progress(bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return {};
  return [](const demir::sim::RunProgress& p) {
    std::fprintf(stderr, "\r  t = %9.2f s   tasks %zu/%zu   messages %llu ", p.t, p.tasks_achieved, p.tasks_total,
                 static_cast<unsigned long long>(p.messages));
    if (p.last) std::fprintf(stderr, "\n");
  };
}

}  // namespace demir::cli
