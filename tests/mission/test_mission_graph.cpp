// Mission::index(): the task DAG built from code (no YAML), its order and its refusals.
#include <demir/mission/mission.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

demir::Task task(const std::string& id, std::vector<std::string> deps = {}, int line = 0) {
  demir::Task t;
  t.id = id;
  t.type = "work";
  t.slots = {demir::Slot{{}, 1, {}}};
  t.deps = std::move(deps);
  t.where = {"m.yaml", line, 3};
  return t;
}

std::vector<demir::InputError> index_errors(demir::Mission& m) {
  try {
    m.index();
  } catch (const demir::InputErrors& e) {
    return e.errors();
  }
  return {};
}

TEST(MissionGraph, TopologicalOrderBreaksTiesByDeclaration) {
  demir::Mission m;
  m.add(task("d", {"b", "c"}));
  m.add(task("c", {"a"}));
  m.add(task("b", {"a"}));
  m.add(task("a"));
  m.index();
  EXPECT_EQ(m.find("a"), 3);
  EXPECT_EQ(m.find("nope"), -1);
  EXPECT_EQ(m.topological_order(), (std::vector<int>{3, 1, 2, 0}));
  EXPECT_EQ(m.predecessors()[0], (std::vector<int>{2, 1}));
  EXPECT_EQ(m.successors()[3], (std::vector<int>{1, 2}));
}

TEST(MissionGraph, RepeatedDependencyCountsOnce) {
  demir::Mission m;
  m.add(task("a"));
  m.add(task("b", {"a", "a"}));
  m.index();
  EXPECT_EQ(m.predecessors()[1], std::vector<int>{0});
}

TEST(MissionGraph, DuplicateIdsAndUnknownDependenciesAreAllReported) {
  demir::Mission m;
  m.add(task("a", {}, 2));
  m.add(task("a", {}, 3));
  m.add(task("b", {"zebra"}, 4));
  const auto errors = index_errors(m);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_STREQ(errors[0].what(), "m.yaml:3:3: duplicate task id 'a' (first declared at m.yaml:2:3)");
  EXPECT_STREQ(errors[1].what(), "m.yaml:4:3: task 'b' depends on unknown task 'zebra'");
}

TEST(MissionGraph, SelfDependencyIsACycle) {
  demir::Mission m;
  m.add(task("a", {"a"}, 5));
  const auto errors = index_errors(m);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_STREQ(errors[0].what(), "m.yaml:5:3: dependency cycle: a -> a");
}

TEST(MissionGraph, LongCycleIsPrintedInDependencyOrder) {
  demir::Mission m;
  m.add(task("free"));
  m.add(task("x", {"z", "free"}, 2));
  m.add(task("y", {"x"}, 3));
  m.add(task("z", {"y"}, 4));
  const auto errors = index_errors(m);
  ASSERT_EQ(errors.size(), 1u);
  const std::string msg = errors[0].message();
  const std::string prefix = "dependency cycle: ";
  ASSERT_EQ(msg.rfind(prefix, 0), 0u) << msg;
  std::vector<std::string> ids;
  for (std::size_t at = prefix.size();;) {
    const std::size_t arrow = msg.find(" -> ", at);
    ids.push_back(msg.substr(at, arrow == std::string::npos ? std::string::npos : arrow - at));
    if (arrow == std::string::npos) break;
    at = arrow + 4;
  }
  ASSERT_EQ(ids.size(), 4u) << msg;
  EXPECT_EQ(ids.front(), ids.back()) << msg;
  // Each arrow goes from a task to one that depends on it.
  for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
    const auto& next = m.tasks()[static_cast<std::size_t>(m.find(ids[i + 1]))];
    EXPECT_NE(std::find(next.deps.begin(), next.deps.end(), ids[i]), next.deps.end()) << msg;
  }
  EXPECT_EQ(msg.find("free"), std::string::npos) << "only the cycle is printed";
}

TEST(MissionGraph, ReqnoSumsTheSlots) {
  demir::Task t = task("a");
  t.slots = {demir::Slot{{"push"}, 2, {}}, demir::Slot{{"camera"}, 1, {}}};
  EXPECT_EQ(t.reqno(), 3);
}

}  // namespace
