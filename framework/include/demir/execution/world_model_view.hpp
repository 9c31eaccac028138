#pragma once
// A WorldView over a WorldModel's ground truth: what a test or a contract suite lets a task
// type see when no agent keeps beliefs. With `declared_objects`, objects stay where the mission
// put them, as a camera-less robot's beliefs do in a run.
#include <demir/interfaces/world_model.hpp>
#include <demir/interfaces/world_view.hpp>

namespace demir {

class WorldModelView final : public WorldView {
 public:
  WorldModelView(const WorldModel& world, const Scenario& scenario, bool declared_objects = false)
      : world_(world), scenario_(scenario), declared_(declared_objects), spatial_(world.features().spatial) {}

  [[nodiscard]] const Scenario& scenario() const override { return scenario_; }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    if (!declared_) return world_.object_pose(id);
    const auto* o = scenario_.object(id);
    return o ? o->pose : std::nullopt;
  }
  [[nodiscard]] double now() const override { return world_.time(); }
  [[nodiscard]] bool spatial() const override { return spatial_; }
  void set_declared_objects(bool v) { declared_ = v; }

 private:
  const WorldModel& world_;
  const Scenario& scenario_;
  bool declared_;
  bool spatial_;
};

}  // namespace demir
