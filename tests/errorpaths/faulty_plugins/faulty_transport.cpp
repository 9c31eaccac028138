// faulty_transport: every message reaches its receivers (every other robot, for a broadcast) in
// the instant it is sent, in send order; a planted fault (fault.hpp) makes it throw.
#include "fault.hpp"

#include <demir/sdk/register.hpp>

#include <map>

namespace {

class FaultyTransport final : public demir::Transport {
 public:
  static void validate_params(const demir::Params& params) { Fault::check_params(params); }
  explicit FaultyTransport(const demir::Params& params) : fault_(params, "faulty_transport") {}
  void open(const std::vector<std::string>& robots, const std::vector<std::string>&, const demir::TransportEnvironment&,
            std::uint64_t) override {
    fault_.check("open");
    robots_ = robots;
    queues_.clear();
  }
  void send(const demir::Envelope& m) override {
    fault_.check("send");
    ++stats_.sent;
    stats_.bytes_sent += m.payload.size();
    for (const auto& r : robots_)
      if (m.to.empty() ? r != m.from : r == m.to) queues_[r].push_back(m);
  }
  std::vector<demir::Envelope> receive(const std::string& robot) override {
    fault_.check("receive");
    std::vector<demir::Envelope> got;
    got.swap(queues_[robot]);
    stats_.delivered += got.size();
    return got;
  }
  [[nodiscard]] std::optional<double> next_delivery() const override { return std::nullopt; }
  [[nodiscard]] demir::TransportStats stats() const override { return stats_; }
  void close() override { fault_.check("close"); }

 private:
  Fault fault_;
  std::vector<std::string> robots_;
  std::map<std::string, std::vector<demir::Envelope>> queues_;
  demir::TransportStats stats_;
};

}  // namespace

DEMIR_REGISTER_TRANSPORT(FaultyTransport, "faulty_transport", "1.0.0",
                         "test plugin: instant, lossless; or a planted fault",
                         R"(transport: {id: faulty_transport, params: {fail_in: send, after: 0, throw: own}})")
