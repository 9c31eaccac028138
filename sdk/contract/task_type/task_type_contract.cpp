// Contract every task type must meet, run on a fixture its author writes (task_fixture.hpp):
// its relinfo checks accept the valid task and refuse each invalid one at FILE:LINE:COL; its
// default cost function gives sane costs; the valid task is achieved by a coalition on the
// fixture's world within the time limit; removing the object it works on makes it fail; what
// save() reports is deterministic; and a state saved mid-execution, carried in a Status
// message through the wire codec as a peer would receive it, restored into a fresh execution,
// continues to completion.
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/protocol/codec.hpp>
#include <demir/sdk/contract/coalition_run.hpp>
#include <demir/sdk/contract/params_contract.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>
#include <demir/sdk/contract/task_fixture.hpp>
#include <demir/sdk/contract/world_with_only.hpp>

#include <cmath>
#include <functional>
#include <optional>

namespace {

using demir::Progress;
using demir::contract::CoalitionRun;
using demir::contract::PluginUnderTest;

// Every refusal, whether thrown alone or as a list.
std::vector<demir::InputError> refusals(const std::function<void()>& f) {
  try {
    f();
  } catch (const demir::InputError& e) {
    return {e};
  } catch (const demir::InputErrors& e) {
    return e.errors();
  }
  return {};
}

// Ids of the scenario's objects named anywhere in a relinfo block.
void collect_objects(const YAML::Node& n, const demir::Scenario& s, std::vector<std::string>& out) {
  if (n.IsScalar()) {
    const auto& v = n.Scalar();
    if (s.object(v) != nullptr && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  } else if (n.IsSequence()) {
    for (const auto& e : n) collect_objects(e, s, out);
  } else if (n.IsMap()) {
    for (const auto& kv : n) collect_objects(kv.second, s, out);
  }
}

// Each member's saved state as a peer gets it: in the TaskInfo of the member's Status, encoded
// to bytes and decoded again (a state over kMaxSavedStateBytes does not survive the trip).
std::vector<std::string> through_status(const std::vector<std::string>& saved, const std::string& task) {
  std::vector<std::string> out;
  for (std::size_t m = 0; m < saved.size(); ++m) {
    demir::protocol::Status status;
    status.task = task, status.executing = true;
    status.tasks.push_back({task, 1, 10.0, 1.0, 1, {"m" + std::to_string(m)}, saved[m]});
    const std::string bytes = demir::protocol::encode({demir::protocol::kProtocolVersion, "m" + std::to_string(m), 1,
                                                       1.0, std::move(status)});
    const auto decoded = demir::protocol::decode(bytes);
    if (!decoded) {
      ADD_FAILURE() << "the status carrying member " << m << "'s state was refused: " << decoded.error;
      out.emplace_back();
      continue;
    }
    out.push_back(std::get<demir::protocol::Status>(decoded.message->body).tasks.at(0).saved);
  }
  return out;
}

class TaskTypeContract : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& put = PluginUnderTest::get();
    if (put.fixture.empty()) GTEST_FAIL() << "the task-type suite needs --fixture FILE.yaml (see docs/sdk.md)";
    fixture_ = demir::contract::load_task_fixture(put.fixture);
    loader_ = put.loader();
    type_ = loader_->create<demir::TaskType>(put.id, fixture_.type_params);
    ASSERT_TRUE(type_);
    ASSERT_EQ(fixture_.valid.type, put.id) << fixture_.valid.where.str() << ": the fixture's valid task is of type '"
                                           << fixture_.valid.type << "', not the plugin under test";
  }

  struct World {
    std::shared_ptr<demir::WorldModel> model;
    demir::Team team;
  };
  World world() const {
    World w{loader_->create<demir::WorldModel>(fixture_.world, fixture_.world_params),
            demir::contract::team_for(fixture_.valid, *type_)};
    w.model->setup(fixture_.scenario, w.team, fixture_.seed);
    return w;
  }

  demir::contract::TaskFixture fixture_;
  std::unique_ptr<demir::PluginLoader> loader_;
  std::shared_ptr<demir::TaskType> type_;
};

TEST_F(TaskTypeContract, AcceptsTheValidTask) {
  const auto errs = refusals([&] { type_->validate(fixture_.valid, fixture_.scenario); });
  for (const auto& e : errs) ADD_FAILURE() << "the valid task was refused: " << e.what();
}

TEST_F(TaskTypeContract, RefusesEachInvalidTaskAtItsLocation) {
  ASSERT_FALSE(fixture_.invalid.empty()) << fixture_.file << ": list at least one task under 'invalid'";
  for (const auto& c : fixture_.invalid) {
    SCOPED_TRACE("invalid task at " + c.where.str());
    const auto errs = refusals([&] { type_->validate(c.task, fixture_.scenario); });
    ASSERT_FALSE(errs.empty()) << "accepted, but should be refused with \"" << c.error << "\"";
    bool found = false;
    for (const auto& e : errs) {
      // The location must point into the fixture, where the author wrote the offending key.
      EXPECT_EQ(e.where().file, fixture_.file) << e.what();
      EXPECT_GT(e.where().line, 0) << e.what();
      EXPECT_GT(e.where().column, 0) << e.what();
      found = found || std::string(e.what()).find(c.error) != std::string::npos;
    }
    EXPECT_TRUE(found) << "refused, but no error says \"" << c.error << "\"; first: " << errs.front().what();
  }
}

TEST_F(TaskTypeContract, RefusesUnknownParameters) {
  const demir::Params bad(demir::load_yaml_string("no_such_parameter_zz: 1", "contract-params"), "contract-params");
  try {
    (void)loader_->create<demir::TaskType>(PluginUnderTest::get().id, bad);
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_parameter_zz"), std::string::npos)
        << "the refusal should name the key: " << e.what();
    EXPECT_GT(e.where().line, 0) << e.what();
  }
}

TEST_F(TaskTypeContract, DefaultCostIsFiniteAndGrowsWithDistance) {
  const std::string cost_id = type_->default_cost_function();
  ASSERT_FALSE(cost_id.empty()) << "default_cost_function() names no cost function";
  const auto cost = loader_->create<demir::CostFunction>(cost_id, {});
  const demir::ScenarioView view(fixture_.scenario);
  const auto team = demir::contract::team_for(fixture_.valid, *type_);
  const demir::Vec2 arena = fixture_.scenario.arena;
  const demir::Vec2 origin = type_->start_location(fixture_.valid, view).value_or(demir::Vec2(arena / 2.0));
  // Walk away from where the task begins, toward the farthest corner, staying in the arena.
  demir::Vec2 corner(origin.x() < arena.x() / 2 ? arena.x() : 0.0, origin.y() < arena.y() / 2 ? arena.y() : 0.0);
  const demir::Vec2 dir = corner - origin;
  double previous = -1.0;
  for (int k = 0; k <= 10; ++k) {
    const demir::Vec2 p = origin + dir * (0.95 * k / 10.0);
    const double c = cost->cost({fixture_.valid, team.robots.front(), demir::Pose2{p, 0.0}, view, type_.get()});
    SCOPED_TRACE("from [" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + "]");
    ASSERT_TRUE(std::isfinite(c)) << "cost " << c << " for a robot that can do the task";
    ASSERT_GE(c, 0.0);
    EXPECT_GE(c, previous * (1 - 1e-12)) << "cost fell from " << previous << " to " << c << " farther away";
    previous = c;
  }
}

TEST_F(TaskTypeContract, CoalitionAchievesTheValidTaskInTime) {
  auto w = world();
  CoalitionRun run(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
  ASSERT_TRUE(run.started()) << "start() returned no execution";
  const auto status = run.run(fixture_.time_limit);
  EXPECT_EQ(status, Progress::Status::achieved)
      << "after " << w.model->time() << " s (limit " << fixture_.time_limit << " s): "
      << (status == Progress::Status::failed ? "failed: " + run.failure() : "still running: " + run.progress().front().detail);
  for (const auto& p : run.progress()) EXPECT_TRUE(p.fraction >= 0.0 && p.fraction <= 1.0) << p.fraction;
  RecordProperty("achieved_after_s", std::to_string(w.model->time()));
}

TEST_F(TaskTypeContract, FixtureWorldProvidesWhatTheTypeNeeds) {
  const auto w = world();
  const auto missing = demir::missing_features(type_->world_needs(), w.model->features());
  for (const auto& m : missing)
    ADD_FAILURE() << "world_needs() asks for " << m << ", which the fixture's world '" << fixture_.world
                  << "' lacks: validation would refuse the valid task there";
}

TEST_F(TaskTypeContract, AchievedInAWorldWithOnlyWhatItNeeds) {
  // What world_needs() leaves out is taken away (world_with_only.hpp): a type that needs more
  // than it declares fails or stalls here, as it would in a world validation let it run in.
  auto w = world();
  const demir::WorldFeatures needs = type_->world_needs();
  if (!demir::missing_features(needs, w.model->features()).empty())
    GTEST_FAIL() << "the fixture's world lacks what the type needs (FixtureWorldProvidesWhatTheTypeNeeds)";
  demir::contract::WorldWithOnly only(w.model, needs);
  CoalitionRun run(*type_, fixture_.valid, only, fixture_.scenario, w.team, fixture_.time_step);
  ASSERT_TRUE(run.started());
  const auto status = run.run(fixture_.time_limit);
  const auto names = demir::feature_names(needs);
  std::string declared;
  for (const auto& n : names) declared += (declared.empty() ? "" : ", ") + n;
  EXPECT_EQ(status, Progress::Status::achieved)
      << "with only what world_needs() declares (" << (declared.empty() ? "nothing" : declared) << "): "
      << (status == Progress::Status::failed ? "failed: " + run.failure() : "still running: " + run.progress().front().detail);
}

TEST_F(TaskTypeContract, FailsWhenItsObjectIsRemoved) {
  std::vector<std::string> objects;
  collect_objects(fixture_.valid.relinfo.node(), fixture_.scenario, objects);
  if (objects.empty()) GTEST_SKIP() << "the valid task refers to no object of the scenario";
  auto w = world();
  CoalitionRun run(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
  ASSERT_TRUE(run.started());
  ASSERT_EQ(run.step(), Progress::Status::running) << "the task ended on its first tick";
  for (const auto& o : objects) w.model->remove_object(o);
  EXPECT_EQ(run.run(fixture_.time_limit), Progress::Status::failed)
      << "objects removed: " << objects.front() << (objects.size() > 1 ? "..." : "") << "; no failure reported";
}

TEST_F(TaskTypeContract, SavedStateIsDeterministic) {
  // Two identical runs must report identical state at every tick, so a coalition member that
  // recovers from a status message resumes where the others believe it is.
  auto history = [&] {
    auto w = world();
    CoalitionRun run(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
    std::vector<std::vector<std::string>> out;
    auto s = Progress::Status::running;
    while (s == Progress::Status::running && w.model->time() < fixture_.time_limit) {
      s = run.step();
      out.push_back(run.saved());
    }
    return out;
  };
  const auto a = history();
  bool any = false;
  for (const auto& tick : a)
    for (const auto& s : tick) any = any || !s.empty();
  if (!any) GTEST_SKIP() << "save() is always empty";
  const auto b = history();
  ASSERT_EQ(a.size(), b.size()) << "the same seed took a different number of ticks";
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "at tick " << i;
  // State that never changes while the task progresses cannot tell anyone where it is.
  EXPECT_NE(a.front(), a.back()) << "save() did not change over the whole execution";
}

TEST_F(TaskTypeContract, RestoredStateContinuesToCompletion) {
  // How many ticks a whole run takes, to save at a third and at two thirds of it.
  std::size_t ticks = 0;
  {
    auto w = world();
    CoalitionRun run(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
    auto s = Progress::Status::running;
    while (s == Progress::Status::running && w.model->time() < fixture_.time_limit) s = run.step(), ++ticks;
    ASSERT_EQ(s, Progress::Status::achieved) << "the valid task is not achieved (see CoalitionAchievesTheValidTaskInTime)";
  }
  bool any_restored = false;
  for (const std::size_t at : {ticks / 3, 2 * ticks / 3}) {
    if (at == 0) continue;
    SCOPED_TRACE("saved after tick " + std::to_string(at) + " of " + std::to_string(ticks));
    auto w = world();
    std::vector<std::string> saved;
    {
      CoalitionRun first(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
      for (std::size_t k = 0; k < at; ++k) ASSERT_EQ(first.step(), Progress::Status::running);
      saved = first.saved();
    }
    if (std::all_of(saved.begin(), saved.end(), [](const std::string& x) { return x.empty(); })) continue;
    for (std::size_t m = 0; m < saved.size(); ++m)
      EXPECT_LE(saved[m].size(), demir::protocol::kMaxSavedStateBytes)
          << "member " << m << "'s state is too long for a status message: peers never receive it";
    // What a robot taking the task over has: the state as its peer's status brought it.
    const auto received = through_status(saved, fixture_.valid.id);
    for (std::size_t m = 0; m < saved.size(); ++m)
      EXPECT_EQ(received[m], saved[m]) << "member " << m << "'s state did not survive the status message";
    saved = received;
    // A fresh execution for each member, where the first run left the world, takes up the state.
    CoalitionRun resumed(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
    ASSERT_TRUE(resumed.started());
    const auto ok = resumed.restore(saved);
    if (std::none_of(ok.begin(), ok.end(), [](bool b) { return b; })) {
      EXPECT_EQ(resumed.saved(), CoalitionRun(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team,
                                              fixture_.time_step).saved())
          << "restore() refused the state but changed the execution";
      continue;
    }
    any_restored = true;
    for (std::size_t m = 0; m < ok.size(); ++m) EXPECT_TRUE(ok[m]) << "member " << m << " refused '" << saved[m] << "'";
    EXPECT_EQ(resumed.saved(), saved) << "save() after restore() is not the state restored";
    const double elapsed = w.model->time();
    const auto status = resumed.run(fixture_.time_limit);
    EXPECT_EQ(status, Progress::Status::achieved)
        << "the resumed execution " << (status == Progress::Status::failed ? "failed: " + resumed.failure() : "timed out")
        << " after " << w.model->time() - elapsed << " s more";
  }
  if (!any_restored) GTEST_SKIP() << "restore() accepts no saved state (the type cannot resume)";
  // Garbage is refused, not taken up.
  auto w = world();
  CoalitionRun fresh(*type_, fixture_.valid, *w.model, fixture_.scenario, w.team, fixture_.time_step);
  const auto before = fresh.saved();
  const auto ok = fresh.restore(std::vector<std::string>(before.size(), "no such state=\x01;;"));
  for (std::size_t m = 0; m < ok.size(); ++m) EXPECT_FALSE(ok[m]) << "member " << m << " accepted a malformed state";
  EXPECT_EQ(fresh.saved(), before) << "a refused restore() changed the execution";
}

DEMIR_PARAMS_CONTRACT_TESTS(TaskTypeParams, demir::plugin::Kind::task_type)

}  // namespace

DEMIR_CONTRACT_MAIN("demir_task_type_contract")
