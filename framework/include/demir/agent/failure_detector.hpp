#pragma once
// When a silent robot is presumed failed (Sec. IV-C precaution), on a radio that loses messages.
//
// A fixed silence misjudges loss for a crash: at 30 % loss, five keepalives lost in a row
// (0.3^5 = 0.24 %) happen to some pair of a 40-robot team every second, and every false
// presumption breaks coalitions and auctions. So each robot estimates, from the gaps in every
// sender's broadcast numbers (Message::cast), the share of that sender's broadcasts it loses,
// and waits for as many keepalive periods as make losing all of them less likely than
// kFalsePresumption: never less than failure_timeout (a loss-free radio behaves as before),
// never more than kMaxTimeoutFactor times it (a crash is still noticed). docs/allocation.md,
// Precaution routines, Failure presumption.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace demir::agent {

class FailureDetector {
 public:
  // Per pair of robots and keepalive period, the chance of presuming a live robot failed that
  // the timeout allows (a 41-robot team over a 400 s mission has ~6.6e5 pair-periods).
  static constexpr double kFalsePresumption = 1e-8;
  static constexpr double kMaxTimeoutFactor = 4.0;

  // `keepalive`: s between one robot's broadcasts at the least; `delivery_delay`: the transport's
  // worst delay, by which a later keepalive may arrive later than the earlier one did.
  FailureDetector(std::size_t robots, double failure_timeout, double keepalive, double delivery_delay);

  // A broadcast numbered `cast` (1, 2, ... per sender) from `robot`, heard for the first time.
  // `after_silence`: the robot was presumed failed, so the gap is an outage, not loss.
  void heard(int robot, std::uint64_t cast, bool after_silence);

  // s of silence after which `robot` is presumed failed.
  [[nodiscard]] double timeout(int robot) const;
  // The share of `robot`'s broadcasts believed lost: its own link's, or the team's if higher
  // (a link heard a few times has too few samples to vouch for itself).
  [[nodiscard]] double loss(int robot) const;
  [[nodiscard]] double team_loss() const { return team_.share(); }  // over every link
  [[nodiscard]] double min_timeout() const { return failure_timeout_; }
  [[nodiscard]] double max_timeout() const { return kMaxTimeoutFactor * failure_timeout_; }

 private:
  // Lost and received broadcasts, decayed so that they describe the last `window` or so.
  struct Counts {
    double lost{0.0}, got{0.0};
    void add(double lost_now, double got_now, double window);
    [[nodiscard]] double share() const { return lost + got > 0 ? lost / (lost + got) : 0.0; }
  };
  struct Link {
    std::uint64_t last{0};  // highest broadcast number heard
    Counts counts;
  };
  std::vector<Link> links_;  // by robot index
  Counts team_;
  double failure_timeout_, keepalive_, delivery_delay_;
};

}  // namespace demir::agent
