#include <demir/agent/failure_detector.hpp>

#include <algorithm>
#include <cmath>

namespace demir::agent {

namespace {
// Broadcasts a link's and the team's estimates describe: a link's follows a robot moving out of
// range within a minute of keepalives; the team's pools every link, so it is steady after a
// few seconds even on a team of two.
constexpr double kLinkWindow = 32;
constexpr double kTeamWindow = 256;
}  // namespace

void FailureDetector::Counts::add(double lost_now, double got_now, double window) {
  lost = std::max(0.0, lost + lost_now);
  got += got_now;
  if (const double total = lost + got; total > window) {
    lost *= window / total;
    got *= window / total;
  }
}

FailureDetector::FailureDetector(std::size_t robots, double failure_timeout, double keepalive, double delivery_delay)
    : links_(robots), failure_timeout_(failure_timeout), keepalive_(keepalive), delivery_delay_(delivery_delay) {}

void FailureDetector::heard(int robot, std::uint64_t cast, bool after_silence) {
  if (robot < 0 || static_cast<std::size_t>(robot) >= links_.size() || cast == 0) return;
  auto& link = links_[static_cast<std::size_t>(robot)];
  double lost = 0;
  if (link.last == 0 || after_silence) {
    // The first broadcast heard, or the first after an outage: a baseline, not a sample of loss.
  } else if (cast > link.last) {
    lost = std::min(static_cast<double>(cast - link.last - 1), kLinkWindow);
  } else {
    lost = -1;  // a reordered one, counted lost when a later one overtook it
  }
  link.last = std::max(link.last, cast);
  link.counts.add(lost, 1, kLinkWindow);
  team_.add(lost, 1, kTeamWindow);
}

double FailureDetector::loss(int robot) const {
  return std::max(links_[static_cast<std::size_t>(robot)].counts.share(), team_.share());
}

double FailureDetector::timeout(int robot) const {
  const double p = loss(robot);
  if (p <= 0) return failure_timeout_;
  if (p >= 1) return max_timeout();
  // Every keepalive period of the silence brings one broadcast; all k of them are lost with
  // probability p^k. The last may come a delivery delay late.
  const double periods = std::ceil(std::log(kFalsePresumption) / std::log(p));
  return std::clamp(periods * keepalive_ + delivery_delay_, failure_timeout_, max_timeout());
}

}  // namespace demir::agent
