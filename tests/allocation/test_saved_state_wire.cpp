// TaskInfo::saved on the wire: any bytes round-trip, and a state over kMaxSavedStateBytes is
// left out (the status itself still goes through) rather than growing the message.
#include <demir/protocol/codec.hpp>

#include <gtest/gtest.h>

using namespace demir::protocol;

namespace {

Message status_with(std::string saved) {
  Status s;
  s.x = 1.0, s.task = "job", s.executing = true;
  s.tasks.push_back({"job", 1, 12.0, 3.0, 1, {"r1"}, std::move(saved)});
  s.achieved = {"prep"};
  return Message{kProtocolVersion, "r1", 4, 2.5, std::move(s)};
}

const Status& status_of(const Decoded& d) { return std::get<Status>(d.message->body); }

TEST(SavedStateWire, AnyBytesRoundTrip) {
  // Not UTF-8, with a NUL: the field is bytes, a task type's state is opaque.
  const std::string state("worked=4.5;\xff\xfe\0tail", 18);
  const auto m = status_with(state);
  const auto d = decode(encode(m));
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(status_of(d).tasks.at(0).saved, state);
  EXPECT_EQ(*d.message, m);
}

TEST(SavedStateWire, AStateAtTheLimitGoesThrough) {
  const std::string state(kMaxSavedStateBytes, 'a');
  const auto d = decode(encode(status_with(state)));
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(status_of(d).tasks.at(0).saved, state);
}

TEST(SavedStateWire, ALongerStateIsLeftOutAndTheStatusStillGoesThrough) {
  const auto m = status_with(std::string(kMaxSavedStateBytes + 1, 'a'));
  const auto bytes = encode(m);
  EXPECT_LT(bytes.size(), 1024u) << "the oversized state was encoded";
  const auto d = decode(bytes);
  ASSERT_TRUE(d) << d.error;
  const auto& s = status_of(d);
  EXPECT_TRUE(s.tasks.at(0).saved.empty());
  EXPECT_EQ(s.tasks.at(0).members, std::vector<std::string>{"r1"});
  EXPECT_EQ(s.achieved, std::vector<std::string>{"prep"});
}

TEST(SavedStateWire, NoStateCostsNoBytes) {
  // An empty state is not written at all: statuses of types that save nothing are unchanged.
  Message m = status_with("");
  const auto without = encode(m);
  std::get<Status>(m.body).tasks[0].saved = "x";
  EXPECT_EQ(encode(m).size(), without.size() + 3);  // tag, length, one byte
}

}  // namespace
