#pragma once
// What a run records as it happens (docs/events.md): every event in order, each robot's pose at
// the trajectory period, and the summary at the end. The runner feeds every recorder it is given
// the same calls; the output folder's three files are one recorder (written when
// RunOptions::out_dir is set), and a caller may add its own (RunOptions::recorders), e.g. an
// experiment runner that keeps its own tables.
#include <demir/agent/event.hpp>
#include <demir/core/geometry.hpp>

#include <string>
#include <string_view>

namespace demir::sim {

class Recorder {
 public:
  virtual ~Recorder() = default;
  // An event the run keeps (within the log's bound), with its events.jsonl line.
  virtual void event(const agent::Event& e, std::string_view line) = 0;
  // A robot's pose at simulated time t, every trajectory period.
  virtual void pose(double t, const std::string& robot, const Pose2& pose) = 0;
  // The run is over (achieved, stopped, or stopped by an error): its summary.json text.
  virtual void finish(const std::string& summary) = 0;
};

}  // namespace demir::sim
