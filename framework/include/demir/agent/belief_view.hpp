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
    for (const auto& d : state.seen) {
      const auto [it, fresh] = seen_.try_emplace(d.object, d.pose);
      if (!fresh && it->second.position == d.pose.position && it->second.heading == d.pose.heading) continue;
      it->second = d.pose;
      ++version_;
    }
  }
  // Changes whenever an object's believed pose does (what a cost may depend on besides the
  // clock, which no cost reads).
  [[nodiscard]] std::uint64_t version() const { return version_; }

 private:
  const Scenario& scenario_;
  bool spatial_;
  double now_{0.0};
  std::map<std::string, Pose2> seen_;
  std::uint64_t version_{0};
};

}  // namespace demir::agent
