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

namespace {

double draw_hashed(std::uint64_t seed, std::uint64_t sender, std::uint64_t seq, std::uint64_t receiver,
                   std::uint32_t purpose) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ sender);
  h = splitmix64(h ^ seq);
  h = splitmix64(h ^ receiver);
  h = splitmix64(h ^ purpose);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

double RadioModel::draw(std::uint64_t seed, const std::string& sender, std::uint64_t seq,
                        const std::string& receiver, std::uint32_t purpose) {
  return draw_hashed(seed, fnv1a(sender), seq, fnv1a(receiver), purpose);
}

double RadioModel::draw(std::uint32_t sender, std::uint64_t seq, std::uint32_t receiver, std::uint32_t purpose) const {
  return draw_hashed(seed_, name_hashes_[sender], seq, name_hashes_[receiver], purpose);
}

std::uint32_t RadioModel::intern(const std::string& robot) {
  const auto [it, fresh] = index_.try_emplace(robot, static_cast<std::uint32_t>(names_.size()));
  if (fresh) {
    names_.push_back(robot);
    name_hashes_.push_back(fnv1a(robot));
    senders_.emplace_back();
    for (auto& s : senders_) s.last.resize(names_.size(), 0.0);
  }
  return it->second;
}

Outcome RadioModel::transmit(const std::string& sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                             const std::vector<std::string>& receivers, const TransportEnvironment& env) {
  const std::uint32_t from = intern(sender);
  scratch_.clear();
  for (const auto& r : receivers) scratch_.push_back(intern(r));
  transmit(from, seq, sent_at, bytes, scratch_, env, scratch_out_);
  Outcome out;
  out.dropped = scratch_out_.dropped;
  out.deliveries.reserve(scratch_out_.deliveries.size());
  for (const auto& c : scratch_out_.deliveries) out.deliveries.push_back({names_[c.receiver], c.at, c.copies});
  return out;
}

void RadioModel::transmit(std::uint32_t sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                          const std::vector<std::uint32_t>& receivers, const TransportEnvironment& env,
                          IndexedOutcome& out) {
  out.deliveries.clear();
  out.dropped = 0;
  Sender& s = senders_.at(sender);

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
      return;
    }
    const double start = std::max(sent_at, s.busy_until);
    s.busy_until = start + static_cast<double>(bytes) / params_.bandwidth;
    s.air.emplace_back(s.busy_until, bytes);
    s.queued += bytes;
    on_air = s.busy_until;
  }

  // A robot without a position is off the air (failed, or not in the world): nothing it sends
  // leaves, nothing reaches it.
  const auto from = env.position(names_[sender]);
  if (!from) {
    out.dropped = receivers.size();
    return;
  }
  for (const std::uint32_t r : receivers) {
    const auto to = env.position(names_.at(r));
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
    if (p_loss > 0.0 && draw(sender, seq, r, kLoss) < p_loss) {
      ++out.dropped;
      continue;
    }
    double at = on_air + params_.latency;
    if (params_.jitter > 0.0) at += params_.jitter * draw(sender, seq, r, kJitter);
    // Jitter must not reorder one sender's messages to one receiver.
    double& last = s.last[r];
    if (at < last) at = last;
    last = at;
    const int copies = (params_.duplicate > 0.0 && draw(sender, seq, r, kDuplicate) < params_.duplicate) ? 2 : 1;
    out.deliveries.push_back({r, at, copies});
  }
}

}  // namespace demir::comms
