#pragma once
// The achievability oracle (docs/reliability.md): from a run's events.jsonl, was the mission
// still achievable after its failures? The tasks not achieved when the last robot failed must
// each be staffed by the robots that survive (the kernel's staffing check, validate_staffing,
// with the reqno each task has by then); precedence then orders them, since the mission is a
// DAG. A robot's capacity is what it had then: its capacity less the reqcs of the tasks
// achieved with it.
//
// Then the verdict: the mission must be achieved exactly when it is achievable, before its
// time limit (the campaign's time bound); a run that ends otherwise is a violation, named for
// how it ended.
#include <demir/mission/mission.hpp>
#include <demir/mission/team.hpp>

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace demir::campaign {

struct Achievability {
  bool achievable{true};
  std::vector<std::string> failed;       // robots with a robot_failed event, in log order
  double last_failure{0.0};              // s; 0 without failures
  std::vector<std::string> open;         // tasks not achieved when the last robot failed
  std::vector<std::string> unstaffable;  // those of `open` the survivors cannot staff
};

// `extra_caps`: per task type, capabilities every member needs (TaskType::required_capabilities).
// Lines that are not events are skipped: the invariant checker reports them.
[[nodiscard]] Achievability achievability(std::istream& events, const Mission& mission, const Team& team,
                                          const std::map<std::string, std::vector<std::string>>& extra_caps = {});

// How the run ended, as runner::RunResult says it.
struct Ending {
  bool achieved{false};
  std::string reason;  // achieved | unachievable: ... | time limit | ...
  double end_time{0.0};
};

// The oracle's violations of one run, each "name: explanation":
//   time_limit             reached the time limit while achievable
//   gave_up                ended unachieved for another reason (e.g. declared unachievable) while achievable
//   achieved_unachievable  achieved although the survivors could not staff a task still open
//   undetected             unachievable, yet the run went on to its time limit instead of saying so
[[nodiscard]] std::vector<std::string> oracle_violations(const Achievability& a, const Ending& e, double time_limit);

}  // namespace demir::campaign
