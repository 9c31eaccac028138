// abstract: a world without space, for scheduling problems (PSPLIB) where only time and
// resources matter. Robots stay where they start and ignore motion commands; the clock runs.
#include <demir/core/id_index.hpp>
#include <demir/sdk/register.hpp>

#include <cmath>
#include <map>
#include <stdexcept>

namespace {

class Abstract final : public demir::WorldModel {
 public:
  static void validate_params(const demir::Params& params) { (void)Abstract(params); }
  explicit Abstract(const demir::Params& params) { params.allow({}); }

  [[nodiscard]] Features features() const override {
    Features f;
    f.spatial = false;
    f.collisions = false;
    f.proximity = false;
    f.gripper = false;
    f.camera = false;
    f.pushing = false;
    return f;
  }

  void setup(const demir::Scenario& scenario, const demir::Team& team, std::uint64_t) override {
    robots_.clear();
    states_.clear();
    objects_.clear();
    time_ = 0.0;
    // Positions mean nothing here; robots without a start sit at the origin, so no seed is needed.
    for (const auto& r : team.robots) {
      demir::RobotState s;
      s.pose = r.start.value_or(demir::Pose2{});
      if (!robots_.add(r.id)) throw demir::InputError("duplicate robot id '" + r.id + "'");
      states_.push_back(s);
    }
    for (const auto& o : scenario.objects) objects_[o.id] = o.pose.value_or(demir::Pose2{});
  }

  void step(double dt) override {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("abstract: step dt must be finite and > 0");
    time_ += dt;
  }

  [[nodiscard]] double time() const override { return time_; }

  [[nodiscard]] demir::RobotState robot(const std::string& id) const override { return state(id); }

  void command(const std::string& id, const demir::RobotCommand&) override { (void)state(id); }

  void disable(const std::string& id) override { state(id).alive = false; }

  [[nodiscard]] std::optional<demir::Pose2> object_pose(const std::string& id) const override {
    const auto it = objects_.find(id);
    if (it == objects_.end()) return std::nullopt;
    return it->second;
  }

  void remove_object(const std::string& id) override { objects_.erase(id); }

 private:
  template <class Self>
  static auto& state_of(Self& self, const std::string& id) {
    const int i = self.robots_.find(id);
    if (i < 0) throw std::invalid_argument("abstract: no robot '" + id + "'");
    return self.states_[static_cast<std::size_t>(i)];
  }
  demir::RobotState& state(const std::string& id) { return state_of(*this, id); }
  [[nodiscard]] const demir::RobotState& state(const std::string& id) const { return state_of(*this, id); }

  // The runner asks for every robot every step: a flat index, not a tree of string compares.
  demir::IdIndex robots_;
  std::vector<demir::RobotState> states_;
  std::map<std::string, demir::Pose2> objects_;
  double time_{0.0};
};

}  // namespace

DEMIR_REGISTER_WORLD_MODEL(Abstract, "abstract", "1.0.0",
                           "No space: robots stay at their start, motion is ignored, only time passes",
                           R"(world:
  id: abstract    # no parameters
)")
