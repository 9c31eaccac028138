// `zmq_radio`: the Transport over real ZeroMQ sockets, with the radio emulated by the shared
// model (demir/comms). Topology (docs/transport.md): one ROUTER, the radio hub, and one DEALER
// per robot whose routing identity is the robot id. A robot's DEALER sends a data frame to the
// hub at once; the hub decides range, loss, latency and bandwidth in simulated time and
// forwards a delivery frame, stamped with the time it may be taken, to each receiver's DEALER,
// which holds it until the clock gets there. Frames bound for the same socket in one round are
// sent back to back in one ZeroMQ message (up to kCoalesce bytes), as a radio driver batches
// packets: per-message socket costs, not bytes, dominate at these sizes.
//
// Determinism: decisions depend on (seed, sender, seq, receiver) and on each sender's own frame
// order, which one DEALER pipe preserves. In `bind` mode, every call that observes the radio
// (receive, next_delivery, stats, close) first settles: it waits, by count, until every frame
// this process put on the wire has gone through the hub and reached its local receivers, so the
// result never depends on how fast the sockets were.
#include <demir/comms/frame.hpp>
#include <demir/comms/ipc_endpoint.hpp>
#include <demir/comms/mailbox.hpp>
#include <demir/comms/printable_id.hpp>
#include <demir/comms/radio_model.hpp>
#include <demir/config/limits.hpp>
#include <demir/sdk/register.hpp>

#include <spdlog/spdlog.h>
#include <zmq.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string_view>
#include <vector>
#include <set>
#include <unordered_map>

namespace {

using demir::comms::Frame;
using demir::comms::FrameKind;
using demir::comms::printable;

std::string unique_inproc() {
  static std::atomic<std::uint64_t> n{0};
  return "inproc://demir-radio-" + std::to_string(n++);
}

// Why binding a tcp:// `endpoint` would fail here ("" when it would not): a trial bind of a
// ZeroMQ socket, so that validate refuses an address of no interface of this machine, or a port
// taken, with the same words as the run would. A tcp bind leaves nothing behind.
std::string tcp_bind_refusal(const std::string& endpoint) {
  if (endpoint.rfind("tcp://", 0) != 0) return "";
  try {
    zmq::context_t context(1);
    zmq::socket_t trial(context, zmq::socket_type::router);
    trial.set(zmq::sockopt::linger, 0);
    trial.bind(endpoint);
    return "";
  } catch (const zmq::error_t& e) {
    return "cannot bind '" + endpoint + "' on this machine: " + e.what();
  }
}

class ZmqRadio final : public demir::Transport {
 public:
  static void validate_params(const demir::Params& params) { (void)ZmqRadio(params); }
  explicit ZmqRadio(const demir::Params& params) {
    params.allow({"range", "loss", "loss_at_range", "latency", "jitter", "bandwidth", "queue", "duplicate",
                  "max_payload", "endpoint", "mode", "timeout"});
    radio_ = demir::comms::RadioParams::read(params);
    endpoint_ = params.string("endpoint", "");
    const std::string mode = params.string("mode", "bind");
    if (mode != "bind" && mode != "connect")
      params.fail("mode", "'mode' must be 'bind' (this process hosts the radio hub) or 'connect' (robots join a hub elsewhere), got '" + mode + "'");
    hosts_hub_ = mode == "bind";
    if (endpoint_.empty()) {
      if (!hosts_hub_) params.fail("mode", "'mode: connect' needs an 'endpoint' (e.g. tcp://127.0.0.1:5555)");
      endpoint_ = unique_inproc();
    }
    if (endpoint_.rfind("inproc://", 0) != 0 && endpoint_.rfind("tcp://", 0) != 0 && endpoint_.rfind("ipc://", 0) != 0)
      params.fail("endpoint", "'endpoint' must start with inproc://, tcp:// or ipc://, got '" + endpoint_ + "'");
    if (!hosts_hub_ && endpoint_.rfind("inproc://", 0) == 0)
      params.fail("endpoint", "an inproc:// endpoint only works within one transport; use tcp:// with 'mode: connect'");
    if (hosts_hub_)
      for (const auto& refusal : {demir::comms::ipc_bind_refusal(endpoint_), tcp_bind_refusal(endpoint_)})
        if (!refusal.empty()) params.fail("endpoint", refusal);
    private_wire_ = hosts_hub_ && endpoint_.rfind("inproc://", 0) == 0;
    timeout_ = params.number("timeout", 5.0, "s");
    if (timeout_ <= 0.0) params.fail("timeout", "'timeout' must be > 0 s");
  }

  ~ZmqRadio() override {
    try {
      close();
    } catch (const std::exception& e) {  // a destructor must not throw; the sockets go anyway
      spdlog::error("zmq_radio: while closing: {}", e.what());
    }
  }

  void open(const std::vector<std::string>& robots, const std::vector<std::string>& local,
            const demir::TransportEnvironment& env, std::uint64_t seed) override {
    close();
    for (const auto& r : robots)
      if (r.empty() || r.size() > demir::comms::kMaxRobotIdSize || r[0] == '\0')
        throw demir::InputError("transport 'zmq_radio': robot id '" + printable(r) +
                                "' cannot be a routing identity (1..255 bytes, not starting with a zero byte)");
    env_ = &env;
    model_.emplace(radio_, seed);
    intern(robots);
    context_.emplace(1);
    try {
      if (hosts_hub_) {
        hub_.emplace(*context_, zmq::socket_type::router);
        tune(*hub_);
        hub_->set(zmq::sockopt::router_mandatory, 1);
        // Again here: the path may have appeared since the parameters were read.
        if (const auto refusal = demir::comms::ipc_bind_refusal(endpoint_); !refusal.empty())
          throw demir::InputError("transport 'zmq_radio': cannot bind " + refusal);
        hub_->bind(endpoint_);
        hub_bound_ = true;
        bound_ = hub_->get(zmq::sockopt::last_endpoint);  // resolves tcp://host:* to the real port
      } else {
        bound_ = endpoint_;
      }
      for (const auto& r : local) {
        const auto index = find(r);
        if (!index) throw demir::InputError("transport 'zmq_radio': local robot '" + r + "' is not in the team");
        Local& l = locals_[*index];
        if (l.socket) continue;  // named twice
        local_order_.push_back(*index);
        l.socket.emplace(*context_, zmq::socket_type::dealer);
        tune(*l.socket);
        l.socket->set(zmq::sockopt::routing_id, r);
        l.socket->connect(bound_);
        std::string hello;
        demir::comms::encode(FrameKind::hello, 0, 0.0, r, {}, {}, hello);
        l.socket->send(zmq::buffer(hello), zmq::send_flags::none);
      }
      // Visit local robots in id order, as a map by id did.
      std::sort(local_order_.begin(), local_order_.end(), [&](auto a, auto b) { return rank_[a] < rank_[b]; });
      open_ = true;
      if (hub_) await_hellos();
    } catch (const zmq::error_t& e) {
      const std::string what = e.what();
      close();
      throw demir::InputError("transport 'zmq_radio': cannot open endpoint '" + endpoint_ + "': " + what);
    }
  }

  void send(const demir::Envelope& m) override {
    if (!open_) {
      ++stats_.dropped;
      return;
    }
    // The runner sends a robot's messages back to back: try the previous sender first.
    if (last_sender_ >= names().size() || names()[last_sender_] != m.from) {
      const auto index = find(m.from);
      if (!index || !locals_[*index].socket)
        throw demir::InputError("transport 'zmq_radio': sender '" + m.from + "' is not a robot attached to this process");
      last_sender_ = *index;
    }
    if (m.payload.size() > radio_.max_payload) {
      spdlog::warn("zmq_radio: '{}' sent {} bytes, above max_payload {}; dropped", m.from, m.payload.size(), radio_.max_payload);
      ++stats_.dropped;
      return;
    }
    if (m.to.size() > demir::comms::kMaxRobotIdSize) {
      ++stats_.dropped;  // cannot name a robot
      return;
    }
    ++stats_.sent;
    stats_.bytes_sent += m.payload.size();
    Local& l = locals_[last_sender_];
    demir::comms::encode(FrameKind::data, l.seq++, env_->now(), m.from, m.to, m.payload, l.out.bytes);
    ++l.out.frames;
    ++unflushed_;
    // Without a local hub nobody settles this side, so frames leave at once.
    if (!hosts_hub_ || l.out.bytes.size() >= kCoalesce) flush(l);
    // Settling now and then bounds the memory held in socket queues.
    if (hub_expected_ >= kSettleEvery) settle();
  }

  std::vector<demir::Envelope> receive(const std::string& robot) override {
    if (!open_) return {};
    settle();
    const auto index = find(robot);
    if (!index) return {};
    auto got = mailbox_.take(*index, env_->now());
    stats_.delivered += got.size();
    return got;
  }

  // Observing the radio settles it first; the sockets are state the caller cannot see, so doing
  // this in a const function changes nothing observable except making the answer exact.
  [[nodiscard]] double max_delivery_delay() const override { return radio_.worst_delay(); }
  [[nodiscard]] double range() const override {
    return radio_.range > 0.0 ? radio_.range : std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] std::optional<double> next_delivery() const override {
    const_cast<ZmqRadio*>(this)->settle();
    return mailbox_.next();
  }
  [[nodiscard]] demir::TransportStats stats() const override {
    const_cast<ZmqRadio*>(this)->settle();
    return stats_;
  }

  void close() override {
    if (!context_) return;
    if (open_) settle();
    stats_.dropped += mailbox_.clear();
    locals_.clear();  // sockets close here, with linger 0
    local_order_.clear();
    outbox_.clear();
    unflushed_ = 0;
    hub_.reset();
    context_.reset();
    if (hub_bound_) demir::comms::remove_ipc_socket(endpoint_);  // the socket this run made
    hub_bound_ = false;
    hub_expected_ = 0;
    open_ = false;
  }

  bool inject_raw(const std::string& robot, const std::string& bytes) override {
    const auto index = find(robot);
    if (!open_ || !index || !locals_[*index].socket) return false;
    Local& l = locals_[*index];
    flush(l);  // keep this robot's order on the wire
    l.socket->send(zmq::buffer(bytes), zmq::send_flags::none);
    if (hosts_hub_) ++hub_expected_;
    return true;
  }

 private:
  static constexpr std::size_t kCoalesce = 64 * 1024;  // bytes per ZeroMQ message, at most (but one frame)
  static constexpr std::uint64_t kSettleEvery = 64;    // messages on the wire before send() settles
  static constexpr std::chrono::microseconds kSpin{50};  // of busy reading before settle() sleeps

  struct Pending {
    std::string bytes;        // frames back to back
    std::uint64_t frames{0};  // how many
  };
  struct Local {
    std::optional<zmq::socket_t> socket;
    std::uint64_t seq{0};       // next sequence number of this sender
    std::uint64_t expected{0};  // messages the local hub sent here, not yet read
    Pending out;                // data frames not yet on the wire
  };

  [[nodiscard]] const std::vector<std::string>& names() const { return ids_; }

  // Robot ids interned to dense indices (the radio model's), and their rank in id order, which
  // the mailbox uses to order ties between senders as it would by id.
  void intern(const std::vector<std::string>& robots) {
    ids_.clear();
    for (const auto& r : robots)
      if (model_->intern(r) == ids_.size()) ids_.push_back(r);  // a repeated id keeps its first index
    by_id_.clear();
    for (std::uint32_t i = 0; i < ids_.size(); ++i) by_id_.emplace_back(ids_[i], i);
    std::sort(by_id_.begin(), by_id_.end());
    rank_.assign(ids_.size(), 0);
    for (std::uint32_t k = 0; k < by_id_.size(); ++k) rank_[by_id_[k].second] = k;
    locals_.clear();
    locals_.resize(ids_.size());
    outbox_.assign(ids_.size(), Pending{});
    last_sender_ = static_cast<std::uint32_t>(ids_.size());
  }

  // Frames come in runs from one sender to one receiver: the last answer is tried first.
  [[nodiscard]] std::optional<std::uint32_t> find(std::string_view id) const {
    if (find_hint_ < ids_.size() && ids_[find_hint_] == id) return find_hint_;
    const auto it = std::lower_bound(by_id_.begin(), by_id_.end(), id,
                                     [](const auto& entry, std::string_view key) { return entry.first < key; });
    if (it == by_id_.end() || it->first != id) return std::nullopt;
    find_hint_ = it->second;
    return it->second;
  }

  [[nodiscard]] bool nothing_awaited() const {
    for (const auto r : local_order_)
      if (locals_[r].expected > 0) return false;
    return true;
  }

  void tune(zmq::socket_t& s) const {
    // Unbounded queues: the radio, not the socket, decides what is dropped (see settle()).
    s.set(zmq::sockopt::sndhwm, 0);
    s.set(zmq::sockopt::rcvhwm, 0);
    s.set(zmq::sockopt::linger, 0);
    // No ZeroMQ message this radio sends is longer than a batch (flushed once it reaches
    // kCoalesce) plus the last delivery appended to it, two copies of a frame at max_payload
    // when duplicated; libzmq drops a peer announcing more before buffering it, so a stranger
    // on a tcp endpoint cannot make the hub hold gigabytes.
    const std::size_t frame = demir::comms::kFrameHeaderSize + 2 * demir::limits::kMaxNameBytes + radio_.max_payload;
    s.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(kCoalesce + 2 * frame));
  }

  // The frames of `out` as a ZeroMQ message that owns their buffer, so the bytes are not copied
  // once more into the socket. `out` starts again with room for as much.
  static zmq::message_t adopt(Pending& out) {
    const std::size_t room = out.bytes.capacity();
    auto* owned = new std::string(std::move(out.bytes));
    out.bytes = std::string();
    out.bytes.reserve(room);
    out.frames = 0;
    // Freed by whichever thread releases the message (an I/O thread over tcp): delete is thread-safe.
    return zmq::message_t(owned->data(), owned->size(), [](void*, void* hint) { delete static_cast<std::string*>(hint); },
                          owned);
  }

  void flush(Local& l) {
    if (l.out.frames == 0) return;
    unflushed_ -= l.out.frames;
    l.socket->send(adopt(l.out), zmq::send_flags::none);
    if (hosts_hub_) ++hub_expected_;
  }

  void flush_hub() {
    for (std::uint32_t receiver = 0; receiver < outbox_.size(); ++receiver) {
      Pending& out = outbox_[receiver];
      if (out.frames == 0) continue;
      const std::uint64_t frames = out.frames;
      try {
        hub_->send(zmq::buffer(names()[receiver]), zmq::send_flags::sndmore);
        hub_->send(adopt(out), zmq::send_flags::none);
        if (locals_[receiver].socket) ++locals_[receiver].expected;
      } catch (const zmq::error_t& e) {
        if (e.num() != EHOSTUNREACH) throw;
        stats_.dropped += frames;  // a receiver whose process is not connected (yet)
      }
      out.bytes.clear();
      out.frames = 0;
    }
  }

  void malformed(std::string_view where, std::string_view peer, const std::string& why) {
    ++stats_.malformed;
    // Every refusal is logged until it gets noisy, then one in a thousand.
    if (stats_.malformed <= 20 || stats_.malformed % 1000 == 0)
      spdlog::warn("zmq_radio: dropped malformed frame at {} from '{}' ({} so far): {}", where, printable(peer),
                   stats_.malformed, why);
  }

  // Reads every part of the current message; false when nothing was waiting.
  static bool read_parts(zmq::socket_t& s, std::vector<zmq::message_t>& parts) {
    parts.clear();
    zmq::message_t msg;
    if (!s.recv(msg, zmq::recv_flags::dontwait)) return false;
    bool more = msg.more();
    parts.push_back(std::move(msg));
    while (more) {
      zmq::message_t next;
      (void)s.recv(next, zmq::recv_flags::none);  // the rest of a multipart message is already here
      more = next.more();
      parts.push_back(std::move(next));
    }
    return true;
  }

  // The ROUTER can route to a peer only once its connection is through; until then a delivery
  // would be dropped, and whether it is would depend on socket timing. So open() waits until
  // every local robot's hello has reached the hub.
  void await_hellos() {
    std::set<std::string> waiting;
    for (const auto r : local_order_) waiting.insert(names()[r]);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
    std::vector<zmq::message_t> parts;
    while (!waiting.empty()) {
      if (!read_parts(*hub_, parts)) {
        if (std::chrono::steady_clock::now() > deadline) {
          close();
          throw demir::InputError("transport 'zmq_radio': robots did not reach the hub at '" + bound_ + "' within " +
                                  std::to_string(timeout_) + " s");
        }
        wait_readable();
        continue;
      }
      const std::string identity(parts[0].to_string_view());
      std::string why;
      std::size_t size = 0;
      std::optional<demir::comms::FrameView> f;
      if (parts.size() == 2) f = demir::comms::decode_prefix(parts[1].to_string_view(), radio_.max_payload, why, size);
      if (waiting.count(identity) && f && f->kind == FrameKind::hello && f->from == identity &&
          size == parts[1].size()) {
        waiting.erase(identity);
      } else {
        hub_message(parts);  // a remote robot already talking
      }
    }
    flush_hub();
  }

  // One message at the hub: [sender identity][data frames back to back].
  void hub_message(std::vector<zmq::message_t>& parts) {
    const std::string_view identity = parts[0].to_string_view();
    const auto sender = find(identity);
    if (hub_expected_ > 0 && sender && locals_[*sender].socket) --hub_expected_;
    if (parts.size() != 2) {
      malformed("hub", identity, "expected one part after the identity, got " + std::to_string(parts.size() - 1));
      return;
    }
    std::string_view rest = parts[1].to_string_view();
    std::string why;
    do {
      std::size_t size = 0;
      const auto f = demir::comms::decode_prefix(rest, radio_.max_payload, why, size);
      if (!f) return malformed("hub", identity, why);  // the rest cannot be delimited
      rest.remove_prefix(size);
      hub_frame(identity, sender, *f);
    } while (!rest.empty());
  }

  void hub_frame(std::string_view identity, std::optional<std::uint32_t> sender, const demir::comms::FrameView& f) {
    if (f.from != identity)
      return malformed("hub", identity, "sender field '" + printable(f.from) + "' does not match the connection");
    if (f.kind == FrameKind::hello) return;  // a remote robot joining
    if (f.kind != FrameKind::data) return malformed("hub", identity, "a delivery frame sent to the radio");
    // Nobody sends from the future; a frame that claims to would hold back every later message
    // of its sender (order is kept), so it is refused.
    if (f.time > env_->now())
      return malformed("hub", identity, "send time " + std::to_string(f.time) + " s is ahead of the radio's clock (" +
                                            std::to_string(env_->now()) + " s)");

    if (!sender) {  // a peer that is not in the team: nobody to hear it from
      ++stats_.dropped;
      return;
    }
    receivers_.clear();
    if (f.to.empty()) {
      for (std::uint32_t r = 0; r < names().size(); ++r)
        if (r != *sender) receivers_.push_back(r);
    } else if (const auto to = find(f.to)) {
      receivers_.push_back(*to);
    } else {
      ++stats_.dropped;
      return;
    }
    model_->transmit(*sender, f.seq, f.time, f.payload.size(), receivers_, *env_, reach_);
    stats_.dropped += reach_.dropped;
    for (const auto& c : reach_.deliveries) {
      Pending& p = outbox_[c.receiver];
      for (int k = 0; k < c.copies; ++k) {
        demir::comms::encode(FrameKind::delivery, f.seq, c.at, f.from, f.to, f.payload, p.bytes);
        ++p.frames;
      }
      if (p.bytes.size() >= kCoalesce) flush_hub();
    }
  }

  // One message at a robot: [delivery frames back to back].
  void robot_message(std::uint32_t robot, Local& l, std::vector<zmq::message_t>& parts) {
    if (l.expected > 0) --l.expected;
    if (parts.size() != 1)
      return malformed(names()[robot], "hub", "expected one part, got " + std::to_string(parts.size()));
    std::string_view rest = parts[0].to_string_view();
    std::string why;
    do {
      std::size_t size = 0;
      const auto f = demir::comms::decode_prefix(rest, radio_.max_payload, why, size);
      if (!f) return malformed(names()[robot], "hub", why);
      rest.remove_prefix(size);
      if (f->kind != FrameKind::delivery) return malformed(names()[robot], "hub", "a data or hello frame sent to a robot");
      const auto from = find(f->from);
      if (!from) return malformed(names()[robot], "hub", "a delivery from '" + printable(f->from) + "', not in the team");
      mailbox_.post(robot, f->time, f->seq, rank_[*from],
                    demir::Envelope{std::string(f->from), std::string(f->to), std::string(f->payload)});
    } while (!rest.empty());
  }

  // Moves everything this process put on the wire through the hub to its receivers.
  void settle() {
    if (!open_) return;
    // Over a private inproc endpoint only this transport's sockets exist, and every message they
    // carry is counted: with nothing counted in flight there is nothing to read. (Over tcp or ipc
    // a peer elsewhere may have sent something, so the sockets are read.)
    if (private_wire_ && unflushed_ == 0 && hub_expected_ == 0 && nothing_awaited()) return;
    for (const auto r : local_order_) flush(locals_[r]);
    const auto start = std::chrono::steady_clock::now();
    const auto deadline = start + std::chrono::duration<double>(timeout_);
    std::vector<zmq::message_t> parts;
    for (;;) {
      bool progressed = false;
      // On the private wire only counted messages exist, so a socket with none counted is not
      // read: an empty read costs ZeroMQ a poll() and getpid() system call each.
      if (hub_) {
        while ((!private_wire_ || hub_expected_ > 0) && read_parts(*hub_, parts)) {
          hub_message(parts);
          progressed = true;
        }
        flush_hub();
      }
      bool waiting = hub_expected_ > 0;
      for (const auto r : local_order_) {
        Local& l = locals_[r];
        while ((!private_wire_ || l.expected > 0) && read_parts(*l.socket, parts)) {
          robot_message(r, l, parts);
          progressed = true;
        }
        waiting = waiting || l.expected > 0;
      }
      if (!waiting) return;
      if (progressed) continue;
      if (std::chrono::steady_clock::now() > deadline) {
        spdlog::error("zmq_radio: messages still on the wire after {} s; counting them as dropped", timeout_);
        stats_.dropped += hub_expected_;
        hub_expected_ = 0;
        for (const auto r : local_order_) {
          stats_.dropped += locals_[r].expected;
          locals_[r].expected = 0;
        }
        return;
      }
      // A frame is usually microseconds away: spin briefly rather than sleep in poll(), since on
      // a busy machine every wake-up can cost a scheduler slice.
      if (std::chrono::steady_clock::now() - start > kSpin) wait_readable();
    }
  }

  void wait_readable() {
    polls_.clear();
    if (hub_) polls_.push_back({hub_->handle(), 0, ZMQ_POLLIN, 0});
    for (const auto r : local_order_) polls_.push_back({locals_[r].socket->handle(), 0, ZMQ_POLLIN, 0});
    zmq::poll(polls_.data(), polls_.size(), std::chrono::milliseconds(10));
  }

  demir::comms::RadioParams radio_;
  std::string endpoint_, bound_;
  bool hosts_hub_{true};
  bool private_wire_{false};  // inproc, in this transport's own context: no peer but its own sockets
  double timeout_{5.0};

  std::optional<zmq::context_t> context_;
  std::optional<zmq::socket_t> hub_;
  std::vector<std::string> ids_;                                   // by index
  std::vector<std::pair<std::string, std::uint32_t>> by_id_;       // sorted by id, for find()
  std::vector<std::uint32_t> rank_;                                // by index: position in id order
  std::vector<Local> locals_;             // by index; a robot of another process has no socket
  std::vector<std::uint32_t> local_order_;  // the local robots, in id order: settle() visits them so
  std::vector<Pending> outbox_;           // by receiver index: hub -> receiver frames not yet on the wire
  std::uint32_t last_sender_{0};
  mutable std::uint32_t find_hint_{0};
  std::uint64_t unflushed_{0};            // data frames encoded but not yet on the wire
  std::vector<zmq::pollitem_t> polls_;
  std::uint64_t hub_expected_{0};  // messages local robots sent that the hub has not read yet

  std::optional<demir::comms::RadioModel> model_;
  demir::comms::Mailbox mailbox_;
  std::vector<std::uint32_t> receivers_;
  demir::comms::IndexedOutcome reach_;
  const demir::TransportEnvironment* env_{nullptr};
  demir::TransportStats stats_;
  bool open_{false};
  bool hub_bound_{false};  // this transport bound endpoint_ (so an ipc socket file there is its own)
};

}  // namespace

DEMIR_REGISTER_TRANSPORT(ZmqRadio, "zmq_radio", "1.0.0",
                         "Radio emulation (range, loss, latency, jitter, bandwidth) over real ZeroMQ sockets, inproc or tcp",
                         R"(transport:
  id: zmq_radio
  params:
    range: 0.0            # m; no delivery between robots farther apart (default 0 = unlimited)
    loss: 0.0             # probability in [0, 1] that a copy is lost at distance 0 (default 0)
    loss_at_range: 0.0    # probability at distance = range, linear in between (default: same as loss; needs range)
    latency: 0.0          # s, delay of every copy (default 0: receivable in the same round)
    jitter: 0.0           # s, extra delay uniform in [0, jitter]; never reorders one sender (default 0)
    bandwidth: 0.0        # bytes/s each robot can put on air; messages queue behind each other (default 0 = unlimited)
    queue: 1048576        # bytes a robot may have waiting for air; more is dropped (default 1048576)
    duplicate: 0.0        # probability in [0, 1] that a delivered copy arrives twice (default 0; for tests)
    max_payload: 1048576  # bytes; larger sends are dropped, larger frames counted malformed (default 1048576)
    endpoint: ""          # inproc://NAME, tcp://HOST:PORT (PORT may be *), ipc://PATH (default "": a private inproc endpoint)
    mode: bind            # bind = host the radio hub here; connect = robots join a hub at endpoint (default bind)
    timeout: 5.0          # s of wall time to wait for frames on the wire before counting them dropped (default 5)
)")
