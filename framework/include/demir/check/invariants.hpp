#pragma once
// The run-invariant checker: reads a run's events.jsonl (docs/events.md) and checks what every
// correct allocation must satisfy, whatever the algorithm, world or transport:
//   precedence    no task starts before all its predecessors are achieved
//   exclusive     no robot is in two tasks (or twice in one) at once
//   slots         each starting coalition can be matched to the task's slots by capability
//   duplicate     no task is executed by two coalitions at once for longer than a window
//   completion    when the run reports `achieved`, every task was achieved (and vice versa)
//   final         nothing achieved is lost: no start, stop, failure or second achievement after it
//                 (but a duplicate coalition still executing then may stop within the duplicate window)
//   credited      task_achieved never names a robot that failed before it (beyond the grace)
//   short         a coalition whose member failed, left unable to fill its slots, stops (or is
//                 restaffed) within the detection window, and is never achieved in that state
//   format        lines that are not events, unknown tasks or robots, time going backwards
// Product code: `demir campaign` checks every run with it, the tests every run they make.
#include <demir/core/export.hpp>
#include <demir/mission/mission.hpp>
#include <demir/mission/team.hpp>

#include <istream>
#include <string>
#include <vector>

namespace demir::check {

struct Violation {
  int line{0};            // 1-based line of events.jsonl where it shows; 0 = at the end of the log
  std::string invariant;  // one of the names above
  std::string message;
};

struct InvariantOptions {
  // s; two coalitions on one task are tolerated this long (the time a conflict takes to resolve).
  double duplicate_window{1.0};
  // s; a coalition may go on short of its slots this long after a member fails (the time its
  // leader needs to presume the member failed: failure_timeout plus delivery and a tick).
  double detection_window{6.0};
  // s; a robot that fails this little before a task_achieved naming it may still be credited:
  // its share was done and its confirmation in flight, or the leader still waited for another
  // member's (run_windows: the delay, or over a radio that loses the detection window).
  double credit_grace{0.0};
};

// Checks a log; never throws on bad content (it is reported as `format` violations). Throws
// std::runtime_error only when the file cannot be opened.
DEMIR_API std::vector<Violation> check_invariants(const std::string& events_path, const Mission& mission, const Team& team,
                                        const InvariantOptions& options = {});
DEMIR_API std::vector<Violation> check_invariants(std::istream& events, const Mission& mission, const Team& team,
                                        const InvariantOptions& options = {});

// "events.jsonl:12: [precedence] task b started before a was achieved", one per line.
DEMIR_API std::string format_violations(const std::vector<Violation>& violations, const std::string& file = "events.jsonl");

}  // namespace demir::check
