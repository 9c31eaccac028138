#include "failure_schedule.hpp"

#include <algorithm>

namespace demir::sim {

FailureSchedule::FailureSchedule(std::vector<Failure> failures) : failures_(std::move(failures)) {
  std::stable_sort(failures_.begin(), failures_.end(), [](const Failure& a, const Failure& b) { return a.at < b.at; });
}

std::vector<std::string> FailureSchedule::due(double now) {
  std::vector<std::string> out;
  while (next_ < failures_.size() && failures_[next_].at <= now + 1e-9) {
    const auto& f = failures_[next_++];
    if (failed(f.robot)) continue;
    failed_.push_back(f.robot);
    out.push_back(f.robot);
  }
  return out;
}

bool FailureSchedule::failed(const std::string& robot) const {
  return std::find(failed_.begin(), failed_.end(), robot) != failed_.end();
}

}  // namespace demir::sim
