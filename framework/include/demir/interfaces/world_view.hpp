#pragma once
// WorldView: the read-only picture of the world that cost functions and task types reason on.
// In a run it is backed by a robot's beliefs (last known object poses), not by the engine.
#include <demir/core/geometry.hpp>
#include <demir/mission/scenario.hpp>

#include <optional>
#include <string>

namespace demir {

class WorldView {
 public:
  virtual ~WorldView() = default;
  [[nodiscard]] virtual const Scenario& scenario() const = 0;
  // Last known pose of an object, or nullopt when it is unknown or gone.
  [[nodiscard]] virtual std::optional<Pose2> object_pose(const std::string& id) const = 0;
  [[nodiscard]] virtual double now() const = 0;  // s, simulated
  // False in a world without space (WorldModel::Features::spatial, e.g. `abstract`): locations
  // mean nothing there, travel takes no time, and task types must not drive robots anywhere.
  [[nodiscard]] virtual bool spatial() const { return true; }
};

// A WorldView over the scenario as declared: objects where the mission put them.
class ScenarioView final : public WorldView {
 public:
  explicit ScenarioView(const Scenario& s, double now = 0.0, bool spatial = true)
      : s_(s), now_(now), spatial_(spatial) {}
  [[nodiscard]] const Scenario& scenario() const override { return s_; }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    const auto* o = s_.object(id);
    return o ? o->pose : std::nullopt;
  }
  [[nodiscard]] double now() const override { return now_; }
  [[nodiscard]] bool spatial() const override { return spatial_; }

 private:
  const Scenario& s_;
  double now_;
  bool spatial_;
};

}  // namespace demir
