#pragma once
// TieBreakRule: decides between auctions for *different* tasks that compete for the same robots
// (Sec. IV-D). Called by a robot's negotiator whenever it holds offers from two or more
// auctions and can join only one. Same-task conflicts never reach it: the lowest cost wins those.
#include <demir/plugin/plugin.hpp>

#include <string>

namespace demir {

// One side of a conflict, as the deciding robot knows it.
struct AuctionClaim {
  std::string task;        // task id
  int reqno{1};            // robots the task needs (all slots)
  double cost{0.0};        // s, the auctioneer's announced cost for the task
  std::string auctioneer;  // robot id of the auctioneer
};

class DEMIR_API TieBreakRule : public Plugin {
 public:
  static constexpr plugin::Kind kind = plugin::Kind::tie_break_rule;
  ~TieBreakRule() override;
  // True when `a` beats `b`. Must be a strict weak ordering (irreflexive, antisymmetric,
  // transitive) and deterministic, so that every robot resolves a conflict the same way.
  [[nodiscard]] virtual bool wins(const AuctionClaim& a, const AuctionClaim& b) const = 0;
};

}  // namespace demir
