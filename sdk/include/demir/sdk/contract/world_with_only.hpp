#pragma once
// A world reduced to some of its features: the task-type contract runs a type's valid task in
// the fixture's world with only what the type declares it needs (TaskType::world_needs()), so a
// type that relies on something it did not declare fails there instead of being "achieved"
// falsely in a world validation lets it run in. Without `spatial` robots do not move (as in
// `abstract`); without `gripper` grips are dropped; without `camera` nothing is seen; without
// `proximity` there are no IR readings. Collisions and pushing cannot be taken away: they stay
// as the underlying world has them.
#include <demir/interfaces/world_model.hpp>

#include <memory>
#include <string>

namespace demir::contract {

class WorldWithOnly final : public WorldModel {
 public:
  // `inner` is set up already (or is set up through this world).
  WorldWithOnly(std::shared_ptr<WorldModel> inner, WorldFeatures only) : inner_(std::move(inner)), only_(only) {}

  [[nodiscard]] Features features() const override {
    const Features f = inner_->features();
    return {f.spatial && only_.spatial, f.collisions,          f.proximity && only_.proximity,
            f.gripper && only_.gripper, f.camera && only_.camera, f.pushing};
  }
  void setup(const Scenario& scenario, const Team& team, std::uint64_t seed) override { inner_->setup(scenario, team, seed); }
  void step(double dt) override { inner_->step(dt); }
  [[nodiscard]] double time() const override { return inner_->time(); }
  [[nodiscard]] RobotState robot(const std::string& id) const override {
    RobotState s = inner_->robot(id);
    if (!only_.camera) s.seen.clear();
    if (!only_.proximity) s.proximity.clear(), s.proximity_angles.clear();
    return s;
  }
  void command(const std::string& id, const RobotCommand& cmd) override {
    RobotCommand c = cmd;
    if (!only_.spatial) c.linear = 0.0, c.angular = 0.0;
    if (!only_.gripper && c.grip == RobotCommand::Grip::grip) c.grip = RobotCommand::Grip::none, c.grip_object.clear();
    inner_->command(id, c);
  }
  void disable(const std::string& id) override { inner_->disable(id); }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override { return inner_->object_pose(id); }
  void remove_object(const std::string& id) override { inner_->remove_object(id); }

 private:
  std::shared_ptr<WorldModel> inner_;
  WorldFeatures only_;
};

}  // namespace demir::contract
