#include <demir/comms/radio_params.hpp>
#include <demir/config/params.hpp>

#include <algorithm>
#include <string>

namespace demir::comms {

namespace {

double probability(const Params& p, const std::string& key, double fallback) {
  const double v = p.number(key, fallback, "probability");
  if (v > 1.0) p.fail(key, "'" + key + "' is a probability and must be in [0, 1], got " + std::to_string(v));
  return v;
}

}  // namespace

RadioParams RadioParams::read(const Params& p) {
  RadioParams r;
  r.range = p.number("range", r.range, "m");
  r.loss = probability(p, "loss", r.loss);
  if (p.has("loss_at_range")) {
    r.loss_at_range = probability(p, "loss_at_range", 0.0);
    // Equal to `loss` it changes nothing, so the example block (all defaults) stays valid.
    if (r.range <= 0.0 && r.loss_at_range != r.loss)
      p.fail("loss_at_range", "'loss_at_range' needs a finite 'range' (m) to scale with distance");
  }
  r.latency = p.number("latency", r.latency, "s");
  r.jitter = p.number("jitter", r.jitter, "s");
  r.bandwidth = p.number("bandwidth", r.bandwidth, "bytes/s");
  r.queue = p.number("queue", r.queue, "bytes");
  r.duplicate = probability(p, "duplicate", r.duplicate);
  const long max_payload = p.integer("max_payload", static_cast<long>(r.max_payload));
  if (max_payload <= 0 || max_payload > (1L << 30))
    p.fail("max_payload", "'max_payload' must be in [1, 1073741824] bytes, got " + std::to_string(max_payload));
  r.max_payload = static_cast<std::size_t>(max_payload);
  return r;
}

double RadioParams::worst_delay() const {
  const double air = bandwidth > 0.0 ? (queue + static_cast<double>(max_payload)) / bandwidth : 0.0;
  return latency + jitter + air;
}

double RadioParams::loss_at(double distance) const {
  if (loss_at_range < 0.0 || range <= 0.0) return loss;
  const double f = std::clamp(distance / range, 0.0, 1.0);
  return loss + (loss_at_range - loss) * f;
}

}  // namespace demir::comms
