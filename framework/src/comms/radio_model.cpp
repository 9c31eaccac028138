#include <demir/comms/radio_model.hpp>

namespace demir::comms {

namespace {

// What a draw is for, so the loss and jitter of one copy are independent.
enum Purpose : std::uint32_t { kLoss = 1, kJitter = 2, kDuplicate = 3 };

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// FNV-1a: specified bit for bit, unlike std::hash, so draws match across builds and machines.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return h;
}

}  // namespace

RadioModel::RadioModel(RadioParams params, std::uint64_t seed) : params_(params), seed_(seed) {}

double RadioModel::draw(std::uint64_t seed, const std::string& sender, std::uint64_t seq,
                        const std::string& receiver, std::uint32_t purpose) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ fnv1a(sender));
  h = splitmix64(h ^ seq);
  h = splitmix64(h ^ fnv1a(receiver));
  h = splitmix64(h ^ purpose);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

Outcome RadioModel::transmit(const std::string& sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                             const std::vector<std::string>& receivers, const TransportEnvironment& env) {
  Outcome out;
  Sender& s = senders_[sender];

  // The air: one transmission per message (a broadcast is one radio packet), queued behind the
  // sender's earlier ones; a full queue drops the message before it reaches the air.
  double on_air = sent_at;
  if (params_.bandwidth > 0.0) {
    while (!s.air.empty() && s.air.front().first <= sent_at) {
      s.queued -= s.air.front().second;
      s.air.pop_front();
    }
    if (static_cast<double>(s.queued + bytes) > params_.queue && !s.air.empty()) {
      out.dropped = receivers.size();
      return out;
    }
    const double start = std::max(sent_at, s.busy_until);
    s.busy_until = start + static_cast<double>(bytes) / params_.bandwidth;
    s.air.emplace_back(s.busy_until, bytes);
    s.queued += bytes;
    on_air = s.busy_until;
  }

  // A robot without a position is off the air (failed, or not in the world): nothing it sends
  // leaves, nothing reaches it.
  const auto from = env.position(sender);
  if (!from) {
    out.dropped = receivers.size();
    return out;
  }
  for (const std::string& r : receivers) {
    const auto to = env.position(r);
    if (!to) {
      ++out.dropped;
      continue;
    }
    const double d = distance(*from, *to);
    if (params_.range > 0.0 && d > params_.range) {
      ++out.dropped;
      continue;
    }
    const double p_loss = params_.loss_at(d);
    if (p_loss > 0.0 && draw(seed_, sender, seq, r, kLoss) < p_loss) {
      ++out.dropped;
      continue;
    }
    double at = on_air + params_.latency;
    if (params_.jitter > 0.0) at += params_.jitter * draw(seed_, sender, seq, r, kJitter);
    // Jitter must not reorder one sender's messages to one receiver.
    double& last = s.last[r];
    if (at < last) at = last;
    last = at;
    const int copies = (params_.duplicate > 0.0 && draw(seed_, sender, seq, r, kDuplicate) < params_.duplicate) ? 2 : 1;
    out.deliveries.push_back({r, at, copies});
  }
  return out;
}

}  // namespace demir::comms
