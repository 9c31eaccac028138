#pragma once
// Failure injection (RunOptions::failures, the config's `failures:`): which robots stop for good
// at the current tick, in time order, each once.
#include <demir/sim/runner.hpp>

#include <string>
#include <vector>

namespace demir::sim {

class FailureSchedule {
 public:
  explicit FailureSchedule(std::vector<Failure> failures);
  // The robots whose failure time has come by `now` and that have not failed before.
  [[nodiscard]] std::vector<std::string> due(double now);
  [[nodiscard]] bool failed(const std::string& robot) const;

 private:
  std::vector<Failure> failures_;  // by time; a robot named twice fails at the earlier one
  std::size_t next_{0};
  std::vector<std::string> failed_;
};

}  // namespace demir::sim
