// PSPLIB → Mission + Team, and the run config YAML `demir import psplib` writes.
#include "data_files.hpp"

#include <demir/psplib/conversion.hpp>

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>

namespace {

using demir::test::data_path;

const demir::psplib::Instance& j301_1() {
  static const auto inst = demir::psplib::parse_psplib_file(data_path("j301_1.sm"));
  return inst;
}

const demir::Task& find(const demir::Mission& m, const std::string& id) {
  const int i = m.find(id);
  EXPECT_GE(i, 0) << id;
  return m.tasks().at(static_cast<std::size_t>(i));
}

TEST(PsplibConversion, JobsBecomeWorkTasks) {
  const auto c = demir::psplib::convert(j301_1());
  ASSERT_EQ(c.mission.size(), 30u);  // the dummy source and sink are dropped
  EXPECT_LT(c.mission.find("j1"), 0);
  EXPECT_LT(c.mission.find("j32"), 0);
  const auto& j2 = find(c.mission, "j2");
  EXPECT_EQ(j2.type, "work");
  ASSERT_EQ(j2.slots.size(), 1u);
  EXPECT_EQ(j2.slots[0].capabilities, std::vector<std::string>{"R1"});
  EXPECT_EQ(j2.slots[0].count, 4);
  EXPECT_TRUE(j2.deps.empty());  // its only predecessor was the source
  EXPECT_DOUBLE_EQ(j2.relinfo.required_number("duration", "s"), 8.0);
  EXPECT_EQ(find(c.mission, "j6").deps, std::vector<std::string>{"j2"});
  EXPECT_EQ(find(c.mission, "j20").deps, (std::vector<std::string>{"j5", "j11", "j18"}));  // by job number
  EXPECT_EQ(find(c.mission, "j26").slots[0].capabilities, std::vector<std::string>{"R3"});
}

TEST(PsplibConversion, ArcsMatchTheInstance) {
  const auto& inst = j301_1();
  const auto c = demir::psplib::convert(inst);
  std::size_t arcs = 0, expected = 0;
  for (const auto& t : c.mission.tasks()) arcs += t.deps.size();
  for (const auto& j : inst.jobs)
    if (j.number != 1)
      for (const int s : j.successors) expected += s != 32;
  EXPECT_EQ(arcs, expected);
  EXPECT_EQ(c.mission.topological_order().size(), 30u);
}

TEST(PsplibConversion, OneRobotPerResourceUnit) {
  const auto c = demir::psplib::convert(j301_1());
  ASSERT_EQ(c.team.robots.size(), 12u + 13u + 4u + 12u);
  std::map<std::string, int> per_cap;
  for (const auto& r : c.team.robots) {
    ASSERT_EQ(r.capabilities.size(), 1u);
    ++per_cap[r.capabilities[0]];
  }
  EXPECT_EQ(per_cap["R1"], 12);
  EXPECT_EQ(per_cap["R3"], 4);
  EXPECT_NE(c.team.find("r1_1"), nullptr);
  EXPECT_NE(c.team.find("r1_12"), nullptr);
  EXPECT_EQ(c.team.find("r1_13"), nullptr);
  EXPECT_TRUE(c.team.find("r3_4")->has("R3"));
}

TEST(PsplibConversion, MultiResourceJobsGetSeveralSlots) {
  auto inst = j301_1();
  inst.jobs[1].requests = {4, 0, 2, 0};
  inst.jobs[2].requests = {0, 0, 0, 0};  // no resources: any one robot
  const auto c = demir::psplib::convert(inst);
  const auto& j2 = find(c.mission, "j2");
  ASSERT_EQ(j2.slots.size(), 2u);
  EXPECT_EQ(j2.slots[1].capabilities, std::vector<std::string>{"R3"});
  EXPECT_EQ(j2.slots[1].count, 2);
  EXPECT_EQ(j2.reqno(), 6);
  const auto& j3 = find(c.mission, "j3");
  ASSERT_EQ(j3.slots.size(), 1u);
  EXPECT_TRUE(j3.slots[0].capabilities.empty());
  EXPECT_EQ(j3.slots[0].count, 1);
}

TEST(PsplibConversion, RewiresArcsThroughDroppedJobs) {
  // A hand-made instance whose source has a predecessor-free chain behind it: 1 → 2 → 3(sink)
  // where the source is a dummy; and job 2 must keep no deps.
  auto inst = j301_1();
  inst.jobs.resize(3);
  inst.jobs[0].successors = {2};
  inst.jobs[1].successors = {3};
  inst.jobs[2].successors = {};
  inst.jobs[2].duration = 0;
  inst.jobs[2].requests = {0, 0, 0, 0};
  const auto c = demir::psplib::convert(inst);
  ASSERT_EQ(c.mission.size(), 1u);
  EXPECT_TRUE(c.mission.tasks()[0].deps.empty());
}

TEST(PsplibConversion, RunConfigYaml) {
  demir::psplib::ConversionOptions opt;
  opt.seed = 42;
  const std::string text = demir::psplib::run_config_yaml(j301_1(), opt);
  const YAML::Node y = YAML::Load(text);
  EXPECT_EQ(y["name"].as<std::string>(), "j301_1");
  EXPECT_EQ(y["seed"].as<int>(), 42);
  EXPECT_EQ(y["world"]["id"].as<std::string>(), "abstract");
  EXPECT_EQ(y["selection"].as<std::string>(), "dptss");
  EXPECT_DOUBLE_EQ(y["time_limit"].as<double>(), 1580.0);
  ASSERT_EQ(y["team"].size(), 41u);
  EXPECT_EQ(y["team"][0]["id"].as<std::string>(), "r1_1");
  const YAML::Node tasks = y["mission"]["tasks"];
  ASSERT_EQ(tasks.size(), 30u);
  EXPECT_EQ(tasks[0]["id"].as<std::string>(), "j2");
  EXPECT_EQ(tasks[0]["slots"][0]["count"].as<int>(), 4);
  EXPECT_EQ(tasks[0]["relinfo"]["duration"].as<double>(), 8.0);
  EXPECT_FALSE(tasks[0]["deps"].IsDefined());
  EXPECT_EQ(tasks[4]["deps"][0].as<std::string>(), "j2");  // j6
}

}  // namespace
