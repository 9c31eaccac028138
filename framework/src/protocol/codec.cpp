#include <demir/protocol/codec.hpp>

#include "proto/demir_wire.pb.h"  // protobuf_generate keeps the proto/ folder

#include <isa-l/crc.h>

#include <cmath>
#include <type_traits>

namespace demir::protocol {
namespace {

template <class Repeated>
std::vector<std::string> strings(const Repeated& r) {
  return {r.begin(), r.end()};
}
template <class Repeated>
void put(Repeated* r, const std::vector<std::string>& v) {
  r->Reserve(static_cast<int>(v.size()));
  for (const auto& s : v) *r->Add() = s;
}

// Scratch space for the wire message of one encode or decode: protobuf's arena hands out its
// strings and repeated fields, so a message costs no allocation per field (a Status lists every
// achieved task and its coalition). Messages past the first block spill to the heap.
class Scratch {
 public:
  Scratch() : arena_(options(block_)) {}
  wire::WireMessage& message() { return *google::protobuf::Arena::CreateMessage<wire::WireMessage>(&arena_); }

 private:
  static google::protobuf::ArenaOptions options(char* block) {
    google::protobuf::ArenaOptions o;
    o.initial_block = block;
    o.initial_block_size = kBlock;
    return o;
  }
  static constexpr std::size_t kBlock = 8192;
  alignas(8) char block_[kBlock];
  google::protobuf::Arena arena_;
};

// CRC-32 (IEEE 802.3, the same as zlib's and boost::crc_32_type, so the wire is unchanged;
// tests/protocol checks it against Boost's). ISA-L's folds with carry-less multiplication:
// 18 ns for a 90-byte status where zlib's table took 100, and every message is checked once
// sent and once received. Its AVX-512 kernel (ISA-L 2.30) returns with the vector registers'
// upper halves dirty, which made every later SSE instruction of the process slower (string
// copies ran at half speed: the j30 benchmark took 1.6x as long); vzeroupper clears them.
std::uint32_t crc32(std::string_view bytes) {
  const std::uint32_t crc = crc32_gzip_refl(0, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx")) __asm__ volatile("vzeroupper" ::: "memory");
#endif
  return crc;
}

void to_wire(const Body& body, wire::WireMessage& w) {
  std::visit(
      [&](const auto& b) {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, Announce>) {
          auto* m = w.mutable_announce();
          m->set_task(b.task), m->set_auction(b.auction), m->set_reqno(b.reqno), m->set_cost(b.cost);
          put(m->mutable_members(), b.members), m->set_deadline(b.deadline);
        } else if constexpr (std::is_same_v<T, Bid>) {
          auto* m = w.mutable_bid();
          m->set_task(b.task), m->set_auction(b.auction), m->set_auctioneer(b.auctioneer), m->set_cost(b.cost);
          m->set_busy(b.busy);
        } else if constexpr (std::is_same_v<T, Award>) {
          auto* m = w.mutable_award();
          m->set_task(b.task), m->set_auction(b.auction), put(m->mutable_members(), b.members);
          m->set_cost(b.cost), m->set_reqno(b.reqno);
        } else if constexpr (std::is_same_v<T, Reply>) {
          auto* m = w.mutable_reply();
          m->set_task(b.task), m->set_auction(b.auction), m->set_auctioneer(b.auctioneer);
          m->set_accept(b.accept), m->set_reason(b.reason);
        } else if constexpr (std::is_same_v<T, Cancel>) {
          auto* m = w.mutable_cancel();
          m->set_task(b.task), m->set_auction(b.auction), m->set_reason(b.reason);
        } else if constexpr (std::is_same_v<T, Ready>) {
          auto* m = w.mutable_ready();
          m->set_task(b.task), m->set_leader(b.leader), m->set_done(b.done);
        } else if constexpr (std::is_same_v<T, Start>) {
          auto* m = w.mutable_start();
          m->set_task(b.task), put(m->mutable_members(), b.members);
        } else if constexpr (std::is_same_v<T, Stop>) {
          auto* m = w.mutable_stop();
          m->set_task(b.task), put(m->mutable_members(), b.members), m->set_reason(b.reason);
        } else if constexpr (std::is_same_v<T, Achieved>) {
          auto* m = w.mutable_achieved();
          m->set_task(b.task), put(m->mutable_members(), b.members);
        } else if constexpr (std::is_same_v<T, Failed>) {
          auto* m = w.mutable_failed();
          m->set_task(b.task), put(m->mutable_members(), b.members), m->set_reason(b.reason);
        } else if constexpr (std::is_same_v<T, ReqnoChange>) {
          auto* m = w.mutable_reqno_change();
          m->set_task(b.task), m->set_reqno(b.reqno), m->set_previous(b.previous);
        } else if constexpr (std::is_same_v<T, Yield>) {
          auto* m = w.mutable_yield();
          m->set_task(b.task), m->set_for_task(b.for_task);
        } else if constexpr (std::is_same_v<T, Status>) {
          auto* m = w.mutable_status();
          m->set_x(b.x), m->set_y(b.y), m->set_heading(b.heading), m->set_task(b.task);
          m->set_executing(b.executing);
          for (const auto& t : b.tasks) {
            auto* ti = m->add_tasks();
            ti->set_id(t.id), ti->set_state(t.state), ti->set_eta(t.eta), ti->set_cost(t.cost);
            ti->set_reqno(t.reqno), put(ti->mutable_members(), t.members);
            if (t.saved.size() <= kMaxSavedStateBytes) ti->set_saved(t.saved);  // else: the peer starts afresh
          }
          put(m->mutable_achieved(), b.achieved);
          m->set_achieved_from(b.achieved_from);
        } else if constexpr (std::is_same_v<T, Relay>) {
          auto* m = w.mutable_relay();
          m->set_message(b.message), m->set_to(b.to), m->set_hops(b.hops);
        }
      },
      body);
}

// Costs and ETAs may be +infinity (cannot do / unknown); NaN never is meaningful.
bool sane(double v) { return !std::isnan(v); }
bool finite(double v) { return std::isfinite(v); }

std::optional<Body> from_wire(const wire::WireMessage& w, std::string& error) {
  using C = wire::WireMessage::BodyCase;
  auto bad = [&](const char* what) -> std::optional<Body> {
    error = what;
    return std::nullopt;
  };
  switch (w.body_case()) {
    case C::kAnnounce: {
      const auto& m = w.announce();
      if (m.task().empty()) return bad("announce without a task");
      if (m.reqno() < 1) return bad("announce with reqno < 1");
      if (!sane(m.cost()) || !finite(m.deadline())) return bad("announce with a non-numeric cost or deadline");
      return Announce{m.task(), m.auction(), m.reqno(), m.cost(), strings(m.members()), m.deadline()};
    }
    case C::kBid: {
      const auto& m = w.bid();
      if (m.task().empty() || m.auctioneer().empty()) return bad("bid without a task or auctioneer");
      if (!sane(m.cost())) return bad("bid with a non-numeric cost");
      return Bid{m.task(), m.auction(), m.auctioneer(), m.cost(), m.busy()};
    }
    case C::kAward: {
      const auto& m = w.award();
      if (m.task().empty() || m.members().empty()) return bad("award without a task or members");
      if (!sane(m.cost()) || m.reqno() < 1) return bad("award with a bad cost or reqno");
      return Award{m.task(), m.auction(), strings(m.members()), m.cost(), m.reqno()};
    }
    case C::kReply: {
      const auto& m = w.reply();
      if (m.task().empty() || m.auctioneer().empty()) return bad("reply without a task or auctioneer");
      return Reply{m.task(), m.auction(), m.auctioneer(), m.accept(), m.reason()};
    }
    case C::kCancel:
      if (w.cancel().task().empty()) return bad("cancel without a task");
      return Cancel{w.cancel().task(), w.cancel().auction(), w.cancel().reason()};
    case C::kReady:
      if (w.ready().task().empty()) return bad("ready without a task");
      return Ready{w.ready().task(), w.ready().leader(), w.ready().done()};
    case C::kStart:
      if (w.start().task().empty()) return bad("start without a task");
      return Start{w.start().task(), strings(w.start().members())};
    case C::kStop:
      if (w.stop().task().empty()) return bad("stop without a task");
      return Stop{w.stop().task(), strings(w.stop().members()), w.stop().reason()};
    case C::kAchieved:
      if (w.achieved().task().empty()) return bad("achieved without a task");
      return Achieved{w.achieved().task(), strings(w.achieved().members())};
    case C::kFailed:
      if (w.failed().task().empty()) return bad("failed without a task");
      return Failed{w.failed().task(), strings(w.failed().members()), w.failed().reason()};
    case C::kReqnoChange: {
      const auto& m = w.reqno_change();
      if (m.task().empty() || m.reqno() < 1) return bad("reqno change without a task or with reqno < 1");
      return ReqnoChange{m.task(), m.reqno(), m.previous()};
    }
    case C::kYield:
      if (w.yield().task().empty()) return bad("yield without a task");
      return Yield{w.yield().task(), w.yield().for_task()};
    case C::kStatus: {
      const auto& m = w.status();
      if (!finite(m.x()) || !finite(m.y()) || !finite(m.heading())) return bad("status with a non-finite pose");
      Status s{m.x(), m.y(), m.heading(), m.task(), m.executing(), {}, strings(m.achieved()), m.achieved_from()};
      for (const auto& t : m.tasks()) {
        if (t.id().empty() || t.state() < 0 || t.state() > 2) return bad("status with a bad task entry");
        if (!sane(t.eta()) || !sane(t.cost())) return bad("status with a non-numeric eta or cost");
        s.tasks.push_back({t.id(), t.state(), t.eta(), t.cost(), t.reqno(), strings(t.members()),
                           t.saved().size() <= kMaxSavedStateBytes ? t.saved() : std::string()});
      }
      return s;
    }
    case C::kRelay:
      if (w.relay().message().empty() || w.relay().hops() == 0) return bad("relay without a message or hop count");
      return Relay{w.relay().message(), w.relay().to(), w.relay().hops()};
    case C::BODY_NOT_SET: break;
  }
  return bad("message has no body (or a body type this version does not know)");
}

}  // namespace

const char* type_name(const Body& body) {
  static constexpr const char* names[] = {"announce", "bid",    "award",  "reply",  "cancel",
                                          "ready",    "start",  "stop",   "achieved", "failed",
                                          "reqno_change", "yield", "status", "relay"};
  static_assert(std::variant_size_v<Body> == std::size(names));
  return names[body.index()];
}

std::string encode(const Message& message) {
  Scratch scratch;
  wire::WireMessage& w = scratch.message();
  w.set_protocol_version(message.protocol_version);
  w.set_sender(message.sender);
  w.set_seq(message.seq);
  w.set_time(message.time);
  w.set_cast(message.cast);
  to_wire(message.body, w);
  // Sized once, written in place; deterministic so that the same run gives the same bytes
  // (byte counts in summary.json).
  const std::size_t size = w.ByteSizeLong();
  std::string out(size + 4, '\0');
  {
    google::protobuf::io::ArrayOutputStream stream(out.data(), static_cast<int>(size));
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    w.SerializeWithCachedSizes(&coded);
  }
  const std::uint32_t crc = crc32(std::string_view(out).substr(0, size));
  for (std::size_t i = 0; i < 4; ++i) out[size + i] = static_cast<char>((crc >> (8 * i)) & 0xffu);
  return out;
}

Decoded decode(std::string_view bytes) {
  Decoded d;
  if (bytes.size() > kMaxMessageBytes) {
    d.error = "message of " + std::to_string(bytes.size()) + " bytes exceeds the limit of " +
              std::to_string(kMaxMessageBytes);
    return d;
  }
  if (bytes.size() < 4) {
    d.error = "truncated: " + std::to_string(bytes.size()) + " bytes is shorter than the checksum";
    return d;
  }
  const auto body = bytes.substr(0, bytes.size() - 4);
  std::uint32_t crc = 0;
  for (int i = 0; i < 4; ++i)
    crc |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[body.size() + static_cast<std::size_t>(i)]))
           << (8 * i);
  if (crc != crc32(body)) {
    d.error = "truncated or corrupted: checksum mismatch";
    return d;
  }
  Scratch scratch;
  wire::WireMessage& w = scratch.message();
  if (!w.ParseFromArray(body.data(), static_cast<int>(body.size()))) {
    d.error = "not a demir wire message (protobuf parse failed)";
    return d;
  }
  if (w.protocol_version() != kProtocolVersion) {
    d.error = "unsupported protocol version " + std::to_string(w.protocol_version()) + " (this build speaks " +
              std::to_string(kProtocolVersion) + ")";
    return d;
  }
  if (w.sender().empty()) {
    d.error = "message without a sender";
    return d;
  }
  if (w.seq() == 0) {
    d.error = "message without a sequence number";
    return d;
  }
  if (!std::isfinite(w.time()) || w.time() < 0) {
    d.error = "message with a bad time";
    return d;
  }
  auto b = from_wire(w, d.error);
  if (!b) return d;
  d.message = Message{w.protocol_version(), w.sender(), w.seq(), w.time(), std::move(*b), w.cast()};
  return d;
}

}  // namespace demir::protocol
