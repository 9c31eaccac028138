// faulty_world: a world without space (as `abstract`): robots stay where they start, the clock
// runs; a planted fault (fault.hpp) makes it throw.
#include "fault.hpp"

#include <demir/sdk/register.hpp>

#include <map>

namespace {

class FaultyWorld final : public demir::WorldModel {
 public:
  static void validate_params(const demir::Params& params) { Fault::check_params(params); }
  explicit FaultyWorld(const demir::Params& params) : fault_(params, "faulty_world") {}
  [[nodiscard]] Features features() const override {
    fault_.check("features");
    Features f;
    f.spatial = false;
    return f;
  }
  void setup(const demir::Scenario&, const demir::Team& team, std::uint64_t) override {
    fault_.check("setup");
    for (const auto& r : team.robots) robots_[r.id].pose = r.start.value_or(demir::Pose2{});
  }
  void step(double dt) override {
    fault_.check("step");
    time_ += dt;
  }
  [[nodiscard]] double time() const override { return time_; }
  [[nodiscard]] demir::RobotState robot(const std::string& id) const override {
    fault_.check("robot");
    return robots_.at(id);
  }
  void command(const std::string&, const demir::RobotCommand&) override { fault_.check("command"); }
  void disable(const std::string& id) override {
    fault_.check("disable");
    robots_.at(id).alive = false;
  }
  [[nodiscard]] std::optional<demir::Pose2> object_pose(const std::string&) const override { return std::nullopt; }
  void remove_object(const std::string&) override {}

 private:
  Fault fault_;
  std::map<std::string, demir::RobotState> robots_;
  double time_{0.0};
};

}  // namespace

DEMIR_REGISTER_WORLD_MODEL(FaultyWorld, "faulty_world", "1.0.0", "test plugin: no space, only time; or a planted fault",
                           R"(world: {id: faulty_world, params: {fail_in: step, after: 0, throw: own}})")
