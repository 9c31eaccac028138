#include <demir/protocol/codec.hpp>

#include <boost/crc.hpp>
#include <gtest/gtest.h>

#include <limits>

using namespace demir::protocol;

namespace {

Message make(Body body, std::uint64_t seq = 7) {
  Message m;
  m.sender = "r1";
  m.seq = seq;
  m.time = 12.5;
  m.body = std::move(body);
  return m;
}

std::vector<Message> one_of_each() {
  Status st{1.5, -2.0, 0.3, "t2", true, {}, {"t3", "t0"}, 4};  // a window: entries 4 and 5
  st.tasks.push_back({"t2", 1, 40.0, std::numeric_limits<double>::infinity(), 2, {"r1", "r3"}});
  return {make(Announce{"t1", 3, 2, 4.25, {"r1"}, 0.5}),
          make(Bid{"t1", 3, "r2", 6.0, true}),
          make(Award{"t1", 3, {"r1", "r2"}, 6.0, 2}),
          make(Reply{"t1", 3, "r1", false, "busy"}),
          make(Cancel{"t1", 3, "same-task conflict"}),
          make(Ready{"t1", "r1"}),
          make(Start{"t1", {"r1", "r2"}}),
          make(Stop{"t1", {"r1", "r2"}, "member lost"}),
          make(Achieved{"t1", {"r1", "r2"}}),
          make(Failed{"t1", {"r1"}, "object lost"}),
          make(ReqnoChange{"t1", 3, 2}),
          make(Yield{"t1", "t4"}),
          make(st),
          make(Relay{encode(make(Bid{"t1", 3, "r2", 6.0, false})), "r2", 2})};
}

TEST(Codec, EveryMessageTypeRoundTrips) {
  for (const auto& m : one_of_each()) {
    const auto bytes = encode(m);
    const auto d = decode(bytes);
    ASSERT_TRUE(d) << type_name(m.body) << ": " << d.error;
    EXPECT_EQ(*d.message, m) << type_name(m.body);
  }
}

TEST(Codec, ABroadcastsNumberRoundTrips) {
  Message m = make(Status{});
  m.cast = 41;  // the failure detector counts a sender's broadcasts by it
  const auto d = decode(encode(m));
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(d.message->cast, 41u);
  EXPECT_EQ(decode(encode(make(Bid{"t1", 3, "r2", 6.0, true}))).message->cast, 0u) << "a unicast has none";
}

TEST(Codec, ARelayCarriesTheOriginalByteForByte) {
  Message original = make(Announce{"t1", 3, 2, 4.25, {"r1"}, 0.5});
  original.sender = "r7", original.seq = 12, original.cast = 5;
  const auto d = decode(encode(make(Relay{encode(original), "", 1})));
  ASSERT_TRUE(d) << d.error;
  const auto& relay = std::get<Relay>(d.message->body);
  const auto inner = decode(relay.message);
  ASSERT_TRUE(inner) << inner.error;
  EXPECT_EQ(*inner.message, original);  // its sender, number and time stay its own
  EXPECT_FALSE(decode(encode(make(Relay{"", "", 1})))) << "a relay of nothing";
  EXPECT_FALSE(decode(encode(make(Relay{encode(original), "", 0})))) << "a relay that went through nobody";
}

TEST(Codec, EncodingIsDeterministic) {
  for (const auto& m : one_of_each()) EXPECT_EQ(encode(m), encode(m));
}

TEST(Codec, EveryTruncationIsRefused) {
  const auto bytes = encode(make(Award{"t1", 3, {"r1", "r2"}, 6.0, 2}));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const auto d = decode(std::string_view(bytes).substr(0, n));
    EXPECT_FALSE(d) << "prefix of " << n << " bytes accepted";
    EXPECT_FALSE(d.error.empty());
  }
}

TEST(Codec, CorruptedByteIsRefused) {
  auto bytes = encode(make(Bid{"t1", 3, "r2", 6.0, false}));
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  const auto d = decode(bytes);
  EXPECT_FALSE(d);
  EXPECT_NE(d.error.find("checksum"), std::string::npos) << d.error;
}

// The frame's last four bytes are the standard CRC-32 (IEEE 802.3, as zlib's and Boost's) of
// the rest, little-endian: a peer built with any CRC library reads the same frames.
TEST(Codec, TheChecksumIsTheStandardCrc32OfTheBody) {
  for (const auto& m : one_of_each()) {
    const auto bytes = encode(m);
    ASSERT_GT(bytes.size(), 4u);
    boost::crc_32_type crc;
    crc.process_bytes(bytes.data(), bytes.size() - 4);
    std::uint32_t framed = 0;
    for (int i = 0; i < 4; ++i)
      framed |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[bytes.size() - 4 + i])) << (8 * i);
    EXPECT_EQ(framed, crc.checksum()) << type_name(m.body);
  }
}

TEST(Codec, GarbageIsRefused) {
  EXPECT_FALSE(decode("hello, world"));
  EXPECT_FALSE(decode(""));
  EXPECT_FALSE(decode(std::string(3, '\0')));
}

TEST(Codec, OversizedIsRefusedBeforeParsing) {
  const std::string big(kMaxMessageBytes + 1, 'x');
  const auto d = decode(big);
  EXPECT_FALSE(d);
  EXPECT_NE(d.error.find("exceeds"), std::string::npos) << d.error;
}

TEST(Codec, UnknownVersionIsRefusedWithTheVersionInTheReason) {
  auto m = make(Ready{"t1", "r1"});
  m.protocol_version = kProtocolVersion + 1;
  const auto d = decode(encode(m));
  EXPECT_FALSE(d);
  EXPECT_NE(d.error.find("version " + std::to_string(kProtocolVersion + 1)), std::string::npos) << d.error;
}

TEST(Codec, MissingSenderSeqOrBodyIsRefused) {
  auto m = make(Ready{"t1", "r1"});
  m.sender.clear();
  EXPECT_FALSE(decode(encode(m)));
  m = make(Ready{"t1", "r1"}, 0);
  EXPECT_FALSE(decode(encode(m)));
  m = make(Announce{"t1", 3, 0, 1.0, {}, 0.0});  // reqno 0 is meaningless
  EXPECT_FALSE(decode(encode(m)));
  m = make(Bid{"t1", 3, "r2", std::numeric_limits<double>::quiet_NaN(), false});
  EXPECT_FALSE(decode(encode(m)));
}

TEST(Codec, InfiniteCostSurvives) {
  const auto m = make(Bid{"t1", 3, "r2", std::numeric_limits<double>::infinity(), false});
  const auto d = decode(encode(m));
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(*d.message, m);
}

}  // namespace
