#include <demir/agent/relayer.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace demir::agent {

Relayer::Relayer(std::size_t robots, std::uint32_t max_hops, double neighbour_window, double max_age)
    : max_hops_(max_hops),
      neighbour_window_(neighbour_window),
      max_age_(max_age),
      last_direct_(robots, -std::numeric_limits<double>::infinity()) {}

std::optional<protocol::Relay> Relayer::pass_on(const protocol::Message& message, std::string bytes,
                                                const std::string& to, std::uint32_t hops, const std::string& self,
                                                double now) const {
  if (!on() || hops >= max_hops_ || to == self || now - message.time > max_age_) return std::nullopt;
  if (hops == 0 && !to.empty()) return std::nullopt;
  return protocol::Relay{std::move(bytes), to, hops + 1};
}

std::uint32_t relay_hops(int configured, std::size_t robots, double range, double diagonal) {
  if (configured >= 0) return static_cast<std::uint32_t>(configured);
  if (!(range < diagonal) || robots < 3) return 0;  // two robots out of range have nobody to relay
  // Every hop adds a delivery delay to the timing windows (Agent::path_delay): no more than a
  // chain across the arena needs, with one to spare for a detour.
  const auto across = static_cast<std::size_t>(std::ceil(diagonal / range)) + 1;
  return static_cast<std::uint32_t>(std::min<std::size_t>({robots - 1, across, 16}));
}

}  // namespace demir::agent
