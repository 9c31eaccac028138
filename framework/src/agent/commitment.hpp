#pragma once
// What a robot has committed to (docs/allocation.md): the task it was awarded, the coalition it
// is in and how far that coalition has come. An agent holds a current one and at most one queued
// behind it.
#include <demir/agent/executor.hpp>

#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace demir::agent {

struct Commitment {
  int task{-1};
  std::string auctioneer;  // who awarded it
  std::uint64_t auction{0};
  std::string leader;      // the auctioneer if a member, else the lowest member id
  std::vector<std::string> members;  // sorted
  double cost{0.0};
  bool started{false};     // the coalition was in place: the leader said Start
  bool in_place{false};    // this robot stands where the task begins
  bool ready_sent{false};
  bool done_sent{false};   // this member's share is done and the leader was told
  double started_at{0.0};
  double since{0.0};  // s, when this robot committed
  // s, when its auction formed here (every member accepted); +inf: not this robot's auction
  double formed_at{std::numeric_limits<double>::infinity()};
  // s; finite: held alone for members it could not hear (Negotiator::stage), given up at this time
  double staged_until{std::numeric_limits<double>::infinity()};
  std::set<std::string> ready;  // leader: members in place
  std::set<std::string> done;   // leader: members whose share of the started task is done
  std::unique_ptr<Executor> exec;
};

// The coalition's leader: the auctioneer if it is a member, else the lowest member id, so every
// member names the same one.
std::string leader_of(const std::string& auctioneer, const std::vector<std::string>& members);

}  // namespace demir::agent
