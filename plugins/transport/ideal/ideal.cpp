// `ideal`: the in-process transport. Messages go into per-receiver queues in memory; the shared
// radio model (demir/comms) optionally loses, delays or duplicates them. No range, no bandwidth:
// it is the reference the radio emulations are compared against. Without loss, latency or
// duplication (the default) nothing needs a queue per receiver: one instant log serves them all.
#include "instant_log.hpp"

#include <demir/comms/mailbox.hpp>
#include <demir/comms/radio_model.hpp>
#include <demir/core/id_index.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>

namespace {

class Ideal final : public demir::Transport {
 public:
  static void validate_params(const demir::Params& params) { (void)Ideal(params); }
  explicit Ideal(const demir::Params& params) {
    params.allow({"loss", "latency", "duplicate"});
    radio_ = demir::comms::RadioParams::read(params);
  }

  void open(const std::vector<std::string>& robots, const std::vector<std::string>& /*local*/,
            const demir::TransportEnvironment& env, std::uint64_t seed) override {
    env_ = &env;
    model_.emplace(radio_, seed);
    // Robots by index (the radio model's), and each one's rank in id order: the mailbox orders
    // ties between senders as it would by id, without comparing strings per message.
    index_.clear();
    for (const auto& r : robots)
      if (index_.add(r)) (void)model_->intern(r);
    std::vector<std::uint32_t> by_id(index_.size());
    for (std::uint32_t i = 0; i < by_id.size(); ++i) by_id[i] = i;
    std::sort(by_id.begin(), by_id.end(), [&](auto a, auto b) { return index_.id(static_cast<int>(a)) < index_.id(static_cast<int>(b)); });
    rank_.assign(by_id.size(), 0);
    for (std::uint32_t k = 0; k < by_id.size(); ++k) rank_[by_id[k]] = k;
    seq_.assign(index_.size(), 0);
    mailbox_.clear();
    instant_ = radio_.loss == 0.0 && radio_.latency == 0.0 && radio_.duplicate == 0.0;
    log_.open(rank_);
    placement_.reset();
    open_ = true;
  }

  void send(const demir::Envelope& m) override {
    if (!open_) {
      ++stats_.dropped;  // after close (or before open) nothing is on the air
      return;
    }
    const int from = index_.find(m.from);
    if (from < 0) throw demir::InputError("transport 'ideal': sender '" + m.from + "' is not a robot of the team");
    const auto sender = static_cast<std::uint32_t>(from);
    const std::uint64_t seq = seq_[sender]++;
    ++stats_.sent;
    stats_.bytes_sent += m.payload.size();
    if (instant_) return send_now(sender, m);

    receivers_.clear();
    if (m.to.empty()) {
      for (std::uint32_t r = 0; r < index_.size(); ++r)
        if (r != sender) receivers_.push_back(r);
    } else if (const int to = index_.find(m.to); to >= 0) {
      receivers_.push_back(static_cast<std::uint32_t>(to));
    } else {
      ++stats_.dropped;  // nobody by that name to hear it
      return;
    }
    model_->transmit(sender, seq, env_->now(), m.payload.size(), receivers_, *env_, outcome_);
    stats_.dropped += outcome_.dropped;
    // Every receiver's entry shares one envelope, and so the payload's buffer: a broadcast
    // copies no bytes until each receiver takes its copy.
    const auto shared = std::make_shared<const demir::Envelope>(m);
    for (const auto& c : outcome_.deliveries)
      for (int k = 0; k < c.copies; ++k) mailbox_.post(c.receiver, c.at, seq, rank_[sender], shared);
  }

  std::vector<demir::Envelope> receive(const std::string& robot) override {
    std::vector<demir::Envelope> out;
    for (const auto& e : receive_shared(robot)) out.push_back(*e);
    return out;
  }

  std::vector<std::shared_ptr<const demir::Envelope>> receive_shared(const std::string& robot) override {
    if (!open_) return {};
    const int r = index_.find(robot);
    if (r < 0) return {};
    auto got = instant_ ? log_.take(static_cast<std::uint32_t>(r))
                        : mailbox_.take_shared(static_cast<std::uint32_t>(r), env_->now());
    stats_.delivered += got.size();
    return got;
  }

  void receive_view(const std::string& robot, std::vector<const demir::Envelope*>& out,
                    std::vector<std::shared_ptr<const demir::Envelope>>& hold) override {
    if (!instant_) return Transport::receive_view(robot, out, hold);
    hold.clear();
    out.clear();
    const int r = open_ ? index_.find(robot) : -1;
    if (r < 0) return;
    log_.take(static_cast<std::uint32_t>(r), out);  // the log keeps them until the next take
    stats_.delivered += out.size();
  }

  [[nodiscard]] double max_delivery_delay() const override { return radio_.worst_delay(); }
  [[nodiscard]] std::optional<double> next_delivery() const override {
    return instant_ ? log_.next() : mailbox_.next();
  }
  [[nodiscard]] demir::TransportStats stats() const override { return stats_; }

  void close() override {
    stats_.dropped += mailbox_.clear() + log_.pending();
    log_.clear();
    open_ = false;
  }

 private:
  // The instant radio: due at once, lost only to or from a robot off the air, as the radio model
  // would have it with no loss, latency or duplication.
  void send_now(std::uint32_t sender, const demir::Envelope& m) {
    air();
    const auto& off = log_.off_air();
    const bool broadcast = m.to.empty();
    if (off[sender]) {
      stats_.dropped += broadcast ? index_.size() - 1 : 1;
      return;
    }
    std::int64_t to = demir::ideal::InstantLog::kEveryone;
    if (broadcast) {
      stats_.dropped += off_count_;
    } else {
      const int r = index_.find(m.to);
      if (r < 0 || off[static_cast<std::size_t>(r)]) {
        ++stats_.dropped;  // nobody by that name, or off the air
        return;
      }
      to = r;
    }
    log_.post(env_->now(), sender, to, std::make_shared<const demir::Envelope>(m));
  }
  // Who is on the air: read once per placement of the robots (every send, when the environment
  // cannot tell).
  void air() {
    const std::uint64_t now = env_->placement();
    if (now != 0 && placement_ == now) return;
    placement_ = now;
    std::vector<char> off(index_.size(), 0);
    off_count_ = 0;
    for (std::uint32_t r = 0; r < index_.size(); ++r)
      if (!env_->position(index_.id(static_cast<int>(r)))) off[r] = 1, ++off_count_;
    log_.set_off_air(off);
  }

  demir::comms::RadioParams radio_;
  std::optional<demir::comms::RadioModel> model_;
  demir::comms::Mailbox mailbox_;
  demir::IdIndex index_;
  std::vector<std::uint32_t> rank_, receivers_;
  std::vector<std::uint64_t> seq_;  // by robot index
  demir::comms::IndexedOutcome outcome_;
  const demir::TransportEnvironment* env_{nullptr};
  demir::TransportStats stats_;
  bool open_{false};
  bool instant_{false};
  demir::ideal::InstantLog log_;
  std::optional<std::uint64_t> placement_;
  std::size_t off_count_{0};
};

}  // namespace

DEMIR_REGISTER_TRANSPORT(Ideal, "ideal", "1.0.0",
                         "In-process message queues with optional loss, latency and duplication; no range or bandwidth",
                         R"(transport:
  id: ideal
  params:
    loss: 0.0        # probability in [0, 1] that a copy is lost (default 0)
    latency: 0.0     # s, delay of every copy (default 0: receivable in the same round)
    duplicate: 0.0   # probability in [0, 1] that a delivered copy arrives twice (default 0; for tests)
)")
