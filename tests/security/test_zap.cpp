// The ZAP handler and CURVE options on raw sockets over real tcp loopback: who gets through,
// and what the world learns about who sent a message.
#include "security/curve_socket.hpp"
#include "security/zap_authenticator.hpp"

#include <gtest/gtest.h>
#include <zmq_addon.hpp>

#include <chrono>
#include <thread>

namespace {

using demir::distributed::CurveKeyPair;
using demir::distributed::WorldCurve;
using demir::distributed::ZapAuthenticator;
using namespace std::chrono_literals;

#define REQUIRE_CURVE() \
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)"

struct World {
  zmq::context_t context;
  WorldCurve curve;
  std::unique_ptr<ZapAuthenticator> zap;
  zmq::socket_t router{context, zmq::socket_type::router};
  std::string endpoint;

  // `robots`: robot id → its key pair; the world is told the public halves.
  explicit World(const std::map<std::string, CurveKeyPair>& robots) {
    curve.world = demir::distributed::generate_curve_keypair();
    for (const auto& [id, pair] : robots) curve.robots[id] = pair.public_key;
    zap = std::make_unique<ZapAuthenticator>(context, curve.robots);
    router.set(zmq::sockopt::linger, 0);
    demir::distributed::apply_server(router, curve, *zap);
    router.bind("tcp://127.0.0.1:*");
    endpoint = router.get(zmq::sockopt::last_endpoint);
  }
  ~World() {
    router.close();
    zap.reset();
  }
  // A message within `wait`, or an empty vector.
  std::vector<zmq::message_t> receive(std::chrono::milliseconds wait) {
    std::vector<zmq::message_t> parts;
    zmq::pollitem_t item{router.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, wait) > 0) (void)zmq::recv_multipart(router, std::back_inserter(parts));
    return parts;
  }
};

zmq::socket_t dealer(zmq::context_t& ctx, const std::string& id) {
  zmq::socket_t s(ctx, zmq::socket_type::dealer);
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::routing_id, id);
  return s;
}

// Waits (at most 5 s of wall time) until `done` holds.
template <class F>
bool eventually(F&& done) {
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

TEST(Zap, AuthorisedClientExchangesMessagesAndIsNamedByItsKey) {
  REQUIRE_CURVE();
  const CurveKeyPair r1 = demir::distributed::generate_curve_keypair();
  World world({{"r1", r1}, {"r2", demir::distributed::generate_curve_keypair()}});
  zmq::context_t ctx;
  zmq::socket_t agent = dealer(ctx, "r1");
  demir::distributed::apply_client(agent, world.curve.world.public_key, r1.secret_key, r1.public_key);
  agent.connect(world.endpoint);
  agent.send(zmq::str_buffer("hello"), zmq::send_flags::none);

  auto parts = world.receive(5000ms);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].to_string(), "r1");
  EXPECT_EQ(parts[1].to_string(), "hello");
  EXPECT_EQ(demir::distributed::user_id(parts[1]), std::optional<std::string>("r1"));
  // The routing-id part is made by the ROUTER and carries no metadata: check a content part.
  EXPECT_EQ(demir::distributed::user_id(parts[0]), std::nullopt);
  EXPECT_EQ(world.zap->accepted(), 1u);
  EXPECT_EQ(world.zap->refused(), 0u);

  std::array<zmq::const_buffer, 2> reply{zmq::str_buffer("r1"), zmq::str_buffer("welcome")};
  zmq::send_multipart(world.router, reply);
  zmq::pollitem_t item{agent.handle(), 0, ZMQ_POLLIN, 0};
  ASSERT_GT(zmq::poll(&item, 1, 5000ms), 0);
  zmq::message_t answer;
  ASSERT_TRUE(agent.recv(answer));
  EXPECT_EQ(answer.to_string(), "welcome");
}

TEST(Zap, UnknownKeyIsRefusedAndItsMessagesNeverArrive) {
  REQUIRE_CURVE();
  World world({{"r1", demir::distributed::generate_curve_keypair()}});
  const CurveKeyPair stranger = demir::distributed::generate_curve_keypair();
  zmq::context_t ctx;
  zmq::socket_t agent = dealer(ctx, "r1");
  demir::distributed::apply_client(agent, world.curve.world.public_key, stranger.secret_key, stranger.public_key);
  agent.connect(world.endpoint);
  agent.send(zmq::str_buffer("hello"), zmq::send_flags::dontwait);

  ASSERT_TRUE(eventually([&] { return world.zap->refused() >= 1; }));
  EXPECT_TRUE(world.receive(300ms).empty());
  EXPECT_EQ(world.zap->accepted(), 0u);
  EXPECT_EQ(world.zap->refused_keys(), std::set<std::string>{stranger.public_key.z85()});
}

TEST(Zap, ClientWithoutCurveCannotTalkToACurveServer) {
  REQUIRE_CURVE();
  World world({{"r1", demir::distributed::generate_curve_keypair()}});
  zmq::context_t ctx;
  zmq::socket_t agent = dealer(ctx, "r1");  // NULL mechanism
  agent.connect(world.endpoint);
  agent.send(zmq::str_buffer("hello"), zmq::send_flags::dontwait);
  // The mechanisms differ, so the handshake fails before ZAP is asked.
  EXPECT_TRUE(world.receive(500ms).empty());
  EXPECT_EQ(world.zap->accepted(), 0u);
}

TEST(Zap, ClientTrustingAnotherServerKeyCannotTalk) {
  REQUIRE_CURVE();
  World world({{"r1", demir::distributed::generate_curve_keypair()}});
  zmq::context_t ctx;
  zmq::socket_t agent = dealer(ctx, "r1");
  const CurveKeyPair r1 = demir::distributed::generate_curve_keypair();
  const CurveKeyPair impostor = demir::distributed::generate_curve_keypair();
  demir::distributed::apply_client(agent, impostor.public_key, r1.secret_key, r1.public_key);
  agent.connect(world.endpoint);
  agent.send(zmq::str_buffer("hello"), zmq::send_flags::dontwait);
  EXPECT_TRUE(world.receive(500ms).empty());
  EXPECT_EQ(world.zap->accepted(), 0u);
}

// A robot's valid key with another robot's routing id: ZeroMQ lets it in, and the message's
// User-Id says whose key it is, which is what the world compares with the claimed id.
TEST(Zap, UserIdNamesTheKeysOwnerWhateverTheRoutingIdClaims) {
  REQUIRE_CURVE();
  const CurveKeyPair r1 = demir::distributed::generate_curve_keypair();
  World world({{"r1", r1}, {"r2", demir::distributed::generate_curve_keypair()}});
  zmq::context_t ctx;
  zmq::socket_t spoofer = dealer(ctx, "r2");
  demir::distributed::apply_client(spoofer, world.curve.world.public_key, r1.secret_key, r1.public_key);
  spoofer.connect(world.endpoint);
  spoofer.send(zmq::str_buffer("I am r2"), zmq::send_flags::none);
  auto parts = world.receive(5000ms);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].to_string(), "r2");
  const auto owner = demir::distributed::user_id(parts[1]);
  EXPECT_EQ(owner, std::optional<std::string>("r1"));
  EXPECT_EQ(demir::distributed::identity_error(owner, "r2"), "robot 'r2' claimed, but this connection's CURVE key is robot 'r1''s");
  EXPECT_EQ(demir::distributed::identity_error(owner, "r1"), "");
  EXPECT_EQ(demir::distributed::identity_error(std::nullopt, "r1"), "robot 'r1' claimed, but this connection's CURVE key is no robot's");
}

TEST(Zap, WithoutCurveAMessageHasNoUserId) {
  zmq::context_t ctx;
  zmq::socket_t router(ctx, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  router.bind("tcp://127.0.0.1:*");
  zmq::socket_t agent = dealer(ctx, "r1");
  agent.connect(router.get(zmq::sockopt::last_endpoint));
  agent.send(zmq::str_buffer("hello"), zmq::send_flags::none);
  std::vector<zmq::message_t> parts;
  router.set(zmq::sockopt::rcvtimeo, 5000);
  ASSERT_TRUE(zmq::recv_multipart(router, std::back_inserter(parts)));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(demir::distributed::user_id(parts[1]), std::nullopt);
}

TEST(Zap, OnlyOneHandlerPerContext) {
  REQUIRE_CURVE();
  zmq::context_t ctx;
  ZapAuthenticator first(ctx, {});
  try {
    ZapAuthenticator second(ctx, {});
    FAIL() << "a second ZAP handler was bound on the same context";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already bound"), std::string::npos) << e.what();
  }
}

}  // namespace
