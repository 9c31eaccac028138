// Contract every cost function must meet: the selector orders schedules and robots bid with
// these numbers, so they must be finite and >= 0 for a robot that can do the task, never fall as
// the robot is farther from where the task begins, be the same on every robot (deterministic),
// and refuse parameters the function does not know.
//
// The task queried is by default a built-in probe task type (a place and a duration, as
// work-like tasks have); with --fixture FILE (a task-type fixture, task_fixture.hpp) it is the
// fixture's valid task with its own task type, for cost functions tied to one type.
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/sdk/contract/coalition_run.hpp>
#include <demir/sdk/contract/params_contract.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>
#include <demir/sdk/contract/task_fixture.hpp>

#include <cmath>
#include <random>

namespace {

using demir::contract::PluginUnderTest;

// A task done at one place, for a known time: what a cost function reads through the type.
class ProbeTaskType final : public demir::TaskType {
 public:
  ProbeTaskType(demir::Vec2 at, double duration) : at_(at), duration_(duration) {}
  void validate(const demir::Task&, const demir::Scenario&) const override {}
  [[nodiscard]] std::string default_cost_function() const override { return PluginUnderTest::get().id; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task&, const demir::WorldView& w) const override {
    return w.spatial() ? std::optional(at_) : std::nullopt;
  }
  [[nodiscard]] std::optional<demir::Vec2> final_location(const demir::Task& t, const demir::WorldView& w) const override {
    return start_location(t, w);
  }
  [[nodiscard]] double estimated_duration(const demir::Task&, const demir::WorldView&) const override { return duration_; }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task&, demir::ExecutionContext&) const override {
    return nullptr;  // never executed: the suite only asks for costs
  }

 private:
  demir::Vec2 at_;
  double duration_;
};

class CostFunctionContract : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& put = PluginUnderTest::get();
    loader_ = put.loader();
    cost_ = loader_->create<demir::CostFunction>(put.id, {});
    ASSERT_TRUE(cost_);
    if (!put.fixture.empty()) {
      fixture_ = demir::contract::load_task_fixture(put.fixture);
      type_ = loader_->create<demir::TaskType>(fixture_.valid.type, fixture_.type_params);
    } else {
      fixture_.scenario.arena = demir::Vec2(4.0, 3.0);
      fixture_.valid.id = "probe";
      fixture_.valid.type = "contract-probe";
      fixture_.valid.slots.push_back({{"camera"}, 1, {}});
      type_ = std::make_shared<ProbeTaskType>(demir::Vec2(1.0, 1.0), 2.0);
    }
    robot_ = demir::contract::team_for(fixture_.valid, *type_).robots.front();
    view_ = std::make_unique<demir::ScenarioView>(fixture_.scenario);
  }

  [[nodiscard]] double cost_from(const demir::CostFunction& f, demir::Vec2 p, double heading = 0.0) const {
    return f.cost({fixture_.valid, robot_, demir::Pose2{p, heading}, *view_, type_.get()});
  }
  // Seeded points over the whole arena.
  [[nodiscard]] std::vector<demir::Pose2> poses(std::uint64_t seed, int n) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(0.0, fixture_.scenario.arena.x()), uy(0.0, fixture_.scenario.arena.y()),
        uh(-M_PI, M_PI);
    std::vector<demir::Pose2> out;
    for (int i = 0; i < n; ++i) {
      const double x = ux(rng), y = uy(rng);
      out.push_back({demir::Vec2(x, y), uh(rng)});
    }
    return out;
  }

  std::unique_ptr<demir::PluginLoader> loader_;
  std::shared_ptr<demir::CostFunction> cost_;
  demir::contract::TaskFixture fixture_;
  std::shared_ptr<demir::TaskType> type_;
  demir::RobotSpec robot_;
  std::unique_ptr<demir::ScenarioView> view_;
};

TEST_F(CostFunctionContract, FiniteAndNonNegativeEverywhere) {
  for (const auto& p : poses(1, 200)) {
    const double c = cost_from(*cost_, p.position, p.heading);
    ASSERT_TRUE(std::isfinite(c)) << "cost " << c << " from [" << p.position.x() << ", " << p.position.y()
                                  << "] for a robot that can do the task";
    ASSERT_GE(c, 0.0) << "from [" << p.position.x() << ", " << p.position.y() << "]";
  }
}

TEST_F(CostFunctionContract, NeverFallsFartherAway) {
  const demir::Vec2 arena = fixture_.scenario.arena;
  const demir::Vec2 origin = type_->start_location(fixture_.valid, *view_).value_or(demir::Vec2(arena / 2.0));
  // Rays from where the task begins toward each corner.
  for (const demir::Vec2& corner : {demir::Vec2(0, 0), demir::Vec2(arena.x(), 0), demir::Vec2(0, arena.y()), arena}) {
    double previous = -1.0;
    for (int k = 0; k <= 20; ++k) {
      const demir::Vec2 p = origin + (corner - origin) * (k / 20.0);
      const double c = cost_from(*cost_, p);
      EXPECT_GE(c, previous * (1 - 1e-12)) << "cost fell from " << previous << " to " << c << " at [" << p.x() << ", "
                                           << p.y() << "], farther from [" << origin.x() << ", " << origin.y() << "]";
      previous = c;
    }
  }
}

TEST_F(CostFunctionContract, SameAnswerOnEveryRobot) {
  // Every robot must compute the same cost for the same query, or auctions disagree.
  const auto other = loader_->create<demir::CostFunction>(PluginUnderTest::get().id, {});
  for (const auto& p : poses(2, 100)) {
    const double a = cost_from(*cost_, p.position, p.heading);
    EXPECT_EQ(a, cost_from(*cost_, p.position, p.heading)) << "the same instance answered differently";
    EXPECT_EQ(a, cost_from(*other, p.position, p.heading)) << "two instances answered differently";
  }
}

TEST_F(CostFunctionContract, RefusesUnknownParameters) {
  const demir::Params bad(demir::load_yaml_string("no_such_parameter_zz: 1", "contract-params"), "contract-params");
  try {
    (void)loader_->create<demir::CostFunction>(PluginUnderTest::get().id, bad);
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_parameter_zz"), std::string::npos)
        << "the refusal should name the key: " << e.what();
    EXPECT_GT(e.where().line, 0) << e.what();
  }
}

DEMIR_PARAMS_CONTRACT_TESTS(CostFunctionParams, demir::plugin::Kind::cost_function)

}  // namespace

DEMIR_CONTRACT_MAIN("demir_cost_function_contract")
