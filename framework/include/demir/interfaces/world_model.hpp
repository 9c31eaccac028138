#pragma once
// WorldModel: the simulated world — an engine (Box2D, ODE), a kinematic approximation, or an
// abstract world with no space. The runner owns it: setup() once, then step(dt) every tick.
// Agents never see it whole; each robot reads its own RobotState and writes a RobotCommand,
// which is also exactly what crosses the network in distributed mode.
// Units: metres, seconds, radians, kilograms.
#include <demir/core/geometry.hpp>
#include <demir/interfaces/world_features.hpp>
#include <demir/mission/scenario.hpp>
#include <demir/mission/team.hpp>
#include <demir/plugin/plugin.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace demir {

// What a robot perceives of one object (camera), in world coordinates.
struct Detection {
  std::string object;
  std::string kind;
  Pose2 pose;
};

// One robot's sensors and body state after a step.
struct RobotState {
  Pose2 pose;
  double linear{0.0};               // m/s, forward speed
  double angular{0.0};              // rad/s
  std::vector<double> proximity;    // m, one range per IR sensor (max range when nothing seen)
  std::vector<double> proximity_angles;  // rad, sensor bearings relative to heading
  std::string held;                 // id of the object in the gripper, "" when none
  std::vector<Detection> seen;      // camera detections, empty without a camera
  bool alive{true};
};

// What a robot asks of its body for the next step.
struct RobotCommand {
  double linear{0.0};   // m/s, clamped to the robot's max speed by the world
  double angular{0.0};  // rad/s
  enum class Grip { none, grip, release } grip{Grip::none};
  std::string grip_object;  // object to attach when grip == Grip::grip (must be within reach)
};

class DEMIR_API WorldModel : public Plugin {
 public:
  static constexpr plugin::Kind kind = plugin::Kind::world_model;
  ~WorldModel() override;

  // What this world can do: validation refuses a task whose type needs more (world_features.hpp);
  // the world contract checks that each claimed feature works and that an unclaimed one is absent.
  using Features = WorldFeatures;
  [[nodiscard]] virtual Features features() const = 0;

  // Builds the world. Robots and objects without a pose are placed from `seed`, without overlap.
  virtual void setup(const Scenario& scenario, const Team& team, std::uint64_t seed) = 0;
  // Advances the world by dt seconds, applying the last command of every robot.
  virtual void step(double dt) = 0;
  [[nodiscard]] virtual double time() const = 0;  // s since setup

  [[nodiscard]] virtual RobotState robot(const std::string& id) const = 0;
  virtual void command(const std::string& id, const RobotCommand& cmd) = 0;
  // Stops a robot for good (failure injection and detected hardware faults).
  virtual void disable(const std::string& id) = 0;

  // Ground-truth pose of an object, nullopt once removed or when unknown.
  [[nodiscard]] virtual std::optional<Pose2> object_pose(const std::string& id) const = 0;
  // Takes an object out of the world (tests of failure detection, objects lost).
  virtual void remove_object(const std::string& id) = 0;
};

}  // namespace demir
