#pragma once
// The simulation runner: loads the run's plugins, owns the WorldModel, the Transport and one
// Agent per robot, steps simulated time, runs message rounds until quiet before time advances,
// injects failures, and records what happens (events.jsonl, summary.json and trajectories.csv:
// docs/events.md). Its jobs are parts in framework/src/sim: MessageRounds, FailureSchedule,
// StopRule, EventLog, TeamStats, the summary, and the recorders.
#include <demir/agent/event.hpp>
#include <demir/config/run_config.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/agent_endpoint.hpp>
#include <demir/sim/recorder.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace demir::sim {

// A robot that stops for good at simulated time `at` (failure injection).
struct Failure {
  std::string robot;
  double at{0.0};  // s
};

// Where a run stands, for a progress display (RunOptions::progress).
struct RunProgress {
  double t{0.0};  // s, simulated
  std::size_t tasks_achieved{0}, tasks_total{0};
  std::uint64_t messages{0};
  bool last{false};  // the run ends at this tick
};

struct RunOptions {
  std::filesystem::path out_dir;      // where the three files go; empty = write nothing
  bool overwrite{false};              // replace demir's files in a folder not marked as demir's (output_folder.hpp)
  std::vector<Failure> failures;
  double trajectory_period{0.5};      // s between trajectory rows (0 = every step)
  bool deterministic_summary{false};  // leave the wall-clock decision timings out of summary.json
  // Called at most every 0.25 s of wall time and at the last tick; empty: no progress shown.
  std::function<void(const RunProgress&)> progress;
  std::vector<std::shared_ptr<Recorder>> recorders;  // fed besides the output folder's
  std::shared_ptr<Transport> transport;  // used instead of the configured one (scripted tests)
  int max_rounds{1000};               // message rounds per instant before the runner moves on
  AgentFactory agents;                // where each robot's agent lives; empty = LocalAgent here
};

struct RunResult {
  bool achieved{false};
  // achieved | unachievable: ... | stalled: ... | event log limit: ... | time limit (docs/events.md)
  std::string reason;
  double end_time{0.0};
  double completion_time{0.0};  // s, last achievement (or end_time when not achieved)
  std::size_t tasks_total{0}, tasks_achieved{0};
  TransportStats transport;
  std::uint64_t refused{0};  // received payloads the codec refused
  double delivery_delay{0.0};  // s, the transport's max_delivery_delay() (the agents' timing)
  std::uint64_t events_dropped{0};  // events past the log's bound (max_event_log_mb), neither written nor kept
  std::vector<agent::Event> events;
};

// Throws InputErrors for a config the plugins refuse (unknown task type, bad relinfo, bad
// failure injection), PluginError when a plugin cannot be loaded.
DEMIR_API RunResult run(const RunConfig& config, const RunOptions& options, PluginLoader& loader);

// The events.jsonl line of one event (docs/events.md).
DEMIR_API std::string to_json_line(const agent::Event& e);

}  // namespace demir::sim
