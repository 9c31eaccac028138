// Throughput and latency of the zmq_radio transport against raw cppzmq PUSH/PULL measured in the
// same run (docs/performance.md, "Transport (ZeroMQ radio)"). Everything runs on one thread, as
// the simulation runner drives the transport: send a batch, then receive it.
// The radio path is two socket hops (robot DEALER -> hub ROUTER -> robot DEALER) plus encoding
// and the emulation, with frames of one round coalesced into one ZeroMQ message per link; the
// baselines are one PUSH -> PULL hop of the same payloads, one message each and coalesced.
#include <demir/config/params.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/plugin/loader.hpp>

#include <benchmark/benchmark.h>
#include <zmq.hpp>

#include <algorithm>
#include <chrono>
#include <vector>

namespace {

constexpr int kBatch = 256;  // messages in flight at once in the throughput runs

class StillEnv final : public demir::TransportEnvironment {
 public:
  [[nodiscard]] std::optional<demir::Vec2> position(const std::string&) const override { return demir::Vec2(0, 0); }
  [[nodiscard]] double now() const override { return 0.0; }
};

const char* endpoint_of(int transport) { return transport == 0 ? "inproc://bench-raw" : "tcp://127.0.0.1:*"; }

void percentiles(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  state.counters["p50_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

struct Raw {
  zmq::context_t ctx{1};
  zmq::socket_t push{ctx, zmq::socket_type::push}, pull{ctx, zmq::socket_type::pull};
  explicit Raw(int transport) {
    for (auto* s : {&push, &pull}) {
      s->set(zmq::sockopt::sndhwm, 0);
      s->set(zmq::sockopt::rcvhwm, 0);
      s->set(zmq::sockopt::linger, 0);
    }
    pull.bind(endpoint_of(transport));
    push.connect(pull.get(zmq::sockopt::last_endpoint));
  }
};

struct Radio {
  StillEnv env;
  demir::PluginLoader loader;
  std::shared_ptr<demir::Transport> t;
  explicit Radio(int transport) {
    const std::string yaml = transport == 0 ? "{}" : "{endpoint: 'tcp://127.0.0.1:*'}";
    t = loader.create<demir::Transport>("zmq_radio", demir::Params(YAML::Load(yaml), "<bench>"));
    t->open({"a", "b"}, {"a", "b"}, env, 1);
  }
  ~Radio() { t->close(); }
};

// args: transport (0 inproc, 1 tcp), payload bytes
void BM_RawPushPull(benchmark::State& state) {
  Raw raw(static_cast<int>(state.range(0)));
  const std::string payload(static_cast<std::size_t>(state.range(1)), 'x');
  zmq::message_t in;
  for (auto _ : state) {
    for (int i = 0; i < kBatch; ++i) raw.push.send(zmq::buffer(payload), zmq::send_flags::none);
    for (int i = 0; i < kBatch; ++i) (void)raw.pull.recv(in, zmq::recv_flags::none);
    benchmark::DoNotOptimize(in.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

// The same payloads packed back to back into one message per batch, as the radio coalesces:
// what the sockets alone cost at that message count, so the emulation's own cost shows.
void BM_RawPushPullCoalesced(benchmark::State& state) {
  Raw raw(static_cast<int>(state.range(0)));
  const std::string payload(static_cast<std::size_t>(state.range(1)), 'x');
  std::string batch;
  zmq::message_t in;
  for (auto _ : state) {
    batch.clear();
    int messages = 0;
    for (int i = 0; i < kBatch; ++i) {
      batch += payload;
      if (batch.size() >= 64 * 1024 || i == kBatch - 1) {
        raw.push.send(zmq::buffer(batch), zmq::send_flags::none);
        batch.clear();
        ++messages;
      }
    }
    for (int i = 0; i < messages; ++i) (void)raw.pull.recv(in, zmq::recv_flags::none);
    benchmark::DoNotOptimize(in.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}

void BM_ZmqRadio(benchmark::State& state) {
  Radio radio(static_cast<int>(state.range(0)));
  const demir::Envelope m{"a", "b", std::string(static_cast<std::size_t>(state.range(1)), 'x')};
  std::size_t got = 0;
  for (auto _ : state) {
    for (int i = 0; i < kBatch; ++i) radio.t->send(m);
    const auto in = radio.t->receive("b");
    got += in.size();
    benchmark::DoNotOptimize(in.data());
  }
  if (got != static_cast<std::size_t>(state.iterations()) * kBatch) state.SkipWithError("messages lost");
  state.SetItemsProcessed(state.iterations() * kBatch);
}

// One message at a time, from send to the receiver having it.
void BM_RawPushPullLatency(benchmark::State& state) {
  Raw raw(static_cast<int>(state.range(0)));
  const std::string payload(static_cast<std::size_t>(state.range(1)), 'x');
  zmq::message_t in;
  std::vector<double> us;
  us.reserve(1 << 16);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    raw.push.send(zmq::buffer(payload), zmq::send_flags::none);
    (void)raw.pull.recv(in, zmq::recv_flags::none);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  percentiles(state, us);
}

void BM_ZmqRadioLatency(benchmark::State& state) {
  Radio radio(static_cast<int>(state.range(0)));
  const demir::Envelope m{"a", "b", std::string(static_cast<std::size_t>(state.range(1)), 'x')};
  std::vector<double> us;
  us.reserve(1 << 16);
  bool lost = false;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    radio.t->send(m);
    lost = lost || radio.t->receive("b").size() != 1;
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  if (lost) state.SkipWithError("message lost");
  percentiles(state, us);
}

void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"tcp", "bytes"});
  for (int transport : {0, 1})
    for (int bytes : {64, 1024}) b->Args({transport, bytes});
}

}  // namespace

BENCHMARK(BM_RawPushPull)->Apply(args)->MinTime(0.3)->UseRealTime();
BENCHMARK(BM_RawPushPullCoalesced)->Apply(args)->MinTime(0.3)->UseRealTime();
BENCHMARK(BM_ZmqRadio)->Apply(args)->MinTime(0.3)->UseRealTime();
BENCHMARK(BM_RawPushPullLatency)->Apply(args)->MinTime(0.3)->UseRealTime();
BENCHMARK(BM_ZmqRadioLatency)->Apply(args)->MinTime(0.3)->UseRealTime();

BENCHMARK_MAIN();
