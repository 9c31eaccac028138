// IdIndex, the flat id -> dense index table behind Mission::find and Beliefs::robot_index,
// checked against std::map on the cases its shortcuts could get wrong: ids that share their
// first eight bytes, lengths either side of eight, the empty id, and growth (rehashing).
#include <demir/core/id_index.hpp>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <string>

namespace {

TEST(IdIndex, GivesDenseIndicesInOrderAndRefusesRepeats) {
  demir::IdIndex ix;
  EXPECT_EQ(ix.find("a"), -1);
  EXPECT_TRUE(ix.add("r1_1"));
  EXPECT_TRUE(ix.add("r1_10"));
  EXPECT_FALSE(ix.add("r1_1"));
  EXPECT_EQ(ix.size(), 2u);
  EXPECT_EQ(ix.find("r1_1"), 0);
  EXPECT_EQ(ix.find("r1_10"), 1);
  EXPECT_EQ(ix.id(1), "r1_10");
  EXPECT_EQ(ix.find("r1_"), -1);
  EXPECT_EQ(ix.find("r1_100"), -1);
}

TEST(IdIndex, IdsSharingTheirFirstEightBytesAreToldApart) {
  demir::IdIndex ix;
  ix.add("robot_0001");
  ix.add("robot_0002");
  ix.add("robot_00");   // exactly eight bytes, a prefix of both
  ix.add("");
  EXPECT_EQ(ix.find("robot_0001"), 0);
  EXPECT_EQ(ix.find("robot_0002"), 1);
  EXPECT_EQ(ix.find("robot_00"), 2);
  EXPECT_EQ(ix.find(""), 3);
  EXPECT_EQ(ix.find("robot_0003"), -1);
  EXPECT_EQ(ix.find("robot_0"), -1);
  EXPECT_EQ(ix.find(std::string("robot_00\0", 9)), -1) << "a NUL byte is part of the id";
}

TEST(IdIndex, AgreesWithAMapThroughGrowth) {
  std::mt19937 rng(7);
  demir::IdIndex ix;
  std::map<std::string, int> ref;
  for (int i = 0; i < 3000; ++i) {
    std::string id(1 + rng() % 14, 'x');
    for (auto& c : id) c = static_cast<char>('a' + rng() % 3);  // few letters: many near misses
    const bool fresh = ref.emplace(id, static_cast<int>(ref.size())).second;
    EXPECT_EQ(ix.add(id), fresh) << id;
  }
  ASSERT_EQ(ix.size(), ref.size());
  for (const auto& [id, i] : ref) EXPECT_EQ(ix.find(id), i) << id;
  for (int i = 0; i < 2000; ++i) {
    std::string id(1 + rng() % 16, 'x');
    for (auto& c : id) c = static_cast<char>('a' + rng() % 4);
    const auto it = ref.find(id);
    EXPECT_EQ(ix.find(id), it == ref.end() ? -1 : it->second) << id;
  }
}

}  // namespace
