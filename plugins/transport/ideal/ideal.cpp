// `ideal`: the in-process transport. Messages go into per-receiver queues in memory; the shared
// radio model (demir/comms) optionally loses, delays or duplicates them. No range, no bandwidth:
// it is the reference the radio emulations are compared against.
#include <demir/comms/mailbox.hpp>
#include <demir/comms/radio_model.hpp>
#include <demir/sdk/register.hpp>

#include <algorithm>
#include <unordered_map>

namespace {

class Ideal final : public demir::Transport {
 public:
  explicit Ideal(const demir::Params& params) {
    params.allow({"loss", "latency", "duplicate"});
    radio_ = demir::comms::RadioParams::read(params);
  }

  void open(const std::vector<std::string>& robots, const std::vector<std::string>& /*local*/,
            const demir::TransportEnvironment& env, std::uint64_t seed) override {
    robots_ = robots;
    env_ = &env;
    model_.emplace(radio_, seed);
    seq_.clear();
    for (const auto& r : robots_) seq_[r] = 0;
    mailbox_.clear();
    open_ = true;
  }

  void send(const demir::Envelope& m) override {
    if (!open_) {
      ++stats_.dropped;  // after close (or before open) nothing is on the air
      return;
    }
    const auto seq_it = seq_.find(m.from);
    if (seq_it == seq_.end()) throw demir::InputError("transport 'ideal': sender '" + m.from + "' is not a robot of the team");
    const std::uint64_t seq = seq_it->second++;
    ++stats_.sent;
    stats_.bytes_sent += m.payload.size();

    receivers_.clear();
    if (m.to.empty()) {
      for (const auto& r : robots_)
        if (r != m.from) receivers_.push_back(r);
    } else if (std::find(robots_.begin(), robots_.end(), m.to) != robots_.end()) {
      receivers_.push_back(m.to);
    } else {
      ++stats_.dropped;  // nobody by that name to hear it
      return;
    }
    const auto out = model_->transmit(m.from, seq, env_->now(), m.payload.size(), receivers_, *env_);
    stats_.dropped += out.dropped;
    for (const auto& c : out.deliveries)
      for (int k = 0; k < c.copies; ++k) mailbox_.post(c.receiver, c.at, seq, m);
  }

  std::vector<demir::Envelope> receive(const std::string& robot) override {
    if (!open_) return {};
    auto got = mailbox_.take(robot, env_->now());
    stats_.delivered += got.size();
    return got;
  }

  [[nodiscard]] std::optional<double> next_delivery() const override { return mailbox_.next(); }
  [[nodiscard]] demir::TransportStats stats() const override { return stats_; }

  void close() override {
    stats_.dropped += mailbox_.clear();
    open_ = false;
  }

 private:
  demir::comms::RadioParams radio_;
  std::optional<demir::comms::RadioModel> model_;
  demir::comms::Mailbox mailbox_;
  std::vector<std::string> robots_, receivers_;
  std::unordered_map<std::string, std::uint64_t> seq_;
  const demir::TransportEnvironment* env_{nullptr};
  demir::TransportStats stats_;
  bool open_{false};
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
