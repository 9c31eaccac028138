#pragma once
// One generated run of a campaign (docs/reliability.md): the mission, the team, the world, the
// radio, the failures and the seed, as plain values. The generator draws it; run_files writes
// it as the mission and run config `demir run` reads, so a failing run is reproduced from its
// files alone.
#include <demir/config/run_config.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace demir::campaign {

struct SpecSlot {
  std::vector<std::string> capabilities;  // sorted
  int count{1};
};

struct SpecTask {
  std::string id;
  std::vector<SpecSlot> slots;    // one slot is written as reqcap + reqno (the paper's form)
  std::vector<std::string> deps;  // ids of earlier tasks
  double duration{1.0};           // s of joint work
  double x{0.0}, y{0.0};          // m, where the coalition gathers
  double reqcs{0.0};              // capacity each member spends
};

struct SpecRobot {
  std::string id;
  std::vector<std::string> capabilities;  // sorted
  double capacity{std::numeric_limits<double>::infinity()};
  double max_speed{0.075};  // m/s
};

struct SpecFailure {
  std::string robot;
  double at{0.0};  // s
};

// The radio condition: `ideal` (the ideal transport) or one of the zmq_radio kinds, whose
// parameters are those of plugins/transport/zmq_radio (0 = off; range 0 = unlimited).
struct SpecRadio {
  std::string kind{"ideal"};  // ideal | clean | loss | delay | range | mixed
  double range{0.0}, loss{0.0}, latency{0.0}, jitter{0.0}, duplicate{0.0};
  [[nodiscard]] double max_delay() const { return latency + jitter; }  // s, worst case of one copy
};

struct RunSpec {
  std::size_t index{0};  // in the campaign
  std::string id;        // run42: the folder and the config's name
  std::uint64_t campaign_seed{0};
  std::string world{"kinematic"};  // kinematic | abstract | box2d
  double arena_x{5.0}, arena_y{5.0};
  std::vector<SpecTask> tasks;
  std::vector<SpecRobot> robots;
  SpecRadio radio;
  std::vector<SpecFailure> failures;  // by time
  std::uint64_t seed{1};              // the run's own seed
  double time_step{0.1};              // s
  // s: the agents' defaults (the config leaves `agent:` out), which the time bound uses
  double heartbeat_period{AgentConfig{}.heartbeat_period}, failure_timeout{AgentConfig{}.failure_timeout};
  double time_limit{0.0};             // s: the time bound (time_bound.hpp)

  [[nodiscard]] bool spatial() const { return world != "abstract"; }
  // "kinematic/loss/fail": what the summary groups runs by.
  [[nodiscard]] std::string condition() const;
};

}  // namespace demir::campaign
