#pragma once
// The WorldView an agent's cost functions and task types reason on: the mission's scenario,
// objects where the robot last saw them (or where the mission put them), and the agent's clock.
#include <demir/interfaces/world_model.hpp>
#include <demir/interfaces/world_view.hpp>

#include <map>
#include <string>

namespace demir::agent {

class BeliefView final : public WorldView {
 public:
  BeliefView(const Scenario& scenario, bool spatial) : scenario_(scenario), spatial_(spatial) {}
  [[nodiscard]] const Scenario& scenario() const override { return scenario_; }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    if (const auto it = seen_.find(id); it != seen_.end()) return it->second;
    const auto* o = scenario_.object(id);
    return o ? o->pose : std::nullopt;
  }
  [[nodiscard]] double now() const override { return now_; }
  [[nodiscard]] bool spatial() const override { return spatial_; }

  void set_now(double t) { now_ = t; }
  // The camera's detections replace the mission's poses from then on.
  void perceive(const RobotState& state) {
    for (const auto& d : state.seen) seen_[d.object] = d.pose;
  }

 private:
  const Scenario& scenario_;
  bool spatial_;
  double now_{0.0};
  std::map<std::string, Pose2> seen_;
};

}  // namespace demir::agent
