#pragma once
// What one robot believes (Sec. IV-C precaution information): every task's state, reqno,
// precinfo and coalition, and every other robot's last known position, commitment and last
// heard time. The task/robot part is kept directly as the selection's BeliefSnapshot, so a
// decision needs no copy; what selection does not need sits in parallel vectors.
#include <demir/agent/saved_execution.hpp>
#include <demir/core/geometry.hpp>
#include <demir/core/id_index.hpp>
#include <demir/selection/belief_snapshot.hpp>

#include <array>
#include <memory>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir::agent {

struct RobotNews {
  Vec2 position{Vec2::Zero()};
  double status_time{-1.0}; // s, time stamp of the newest status applied (older ones are stale)
  double last_heard{0.0};   // s, simulated; 0 until first heard (every robot starts heard at 0)
  // How much of its Status's achieved list (append-only: the order it learned them) was applied,
  // and the last entry then (a task index), so a keepalive costs only its new entries (on big
  // teams every robot applies every robot's statuses).
  std::uint32_t achieved_applied{0};
  int achieved_last{-1};
  bool known_position{false};
  bool executing{false};
  bool presumed_failed{false};
};

class Beliefs {
 public:
  // `team_index`: the team's ids by position, shared with other agents (null: built here).
  Beliefs(const Mission& mission, const Team& team, const std::string& self, const selection::CostOracle& costs,
          std::shared_ptr<const IdIndex> team_index = nullptr);

  [[nodiscard]] selection::BeliefSnapshot& snapshot() { return snap_; }
  [[nodiscard]] const selection::BeliefSnapshot& snapshot() const { return snap_; }
  [[nodiscard]] const Mission& mission() const { return *snap_.mission; }

  [[nodiscard]] int task_index(std::string_view id) const { return snap_.mission->find(id); }
  [[nodiscard]] int robot_index(std::string_view id) const { return robot_index_->find(id); }
  [[nodiscard]] const IdIndex& robot_ids() const { return *robot_index_; }
  [[nodiscard]] const std::string& robot_id(int index) const { return snap_.robots[static_cast<std::size_t>(index)].id; }
  [[nodiscard]] const std::string& task_id(int index) const { return mission().tasks()[static_cast<std::size_t>(index)].id; }
  [[nodiscard]] selection::TaskBelief& task(int index) { return snap_.tasks[static_cast<std::size_t>(index)]; }
  [[nodiscard]] const selection::TaskBelief& task(int index) const { return snap_.tasks[static_cast<std::size_t>(index)]; }
  [[nodiscard]] RobotNews& news(int robot) { return peers_[static_cast<std::size_t>(robot)].news; }
  [[nodiscard]] const RobotNews& news(int robot) const { return peers_[static_cast<std::size_t>(robot)].news; }
  [[nodiscard]] std::size_t robot_count() const { return snap_.robots.size(); }

  [[nodiscard]] bool achieved(int task) const { return this->task(task).state() == TaskState::achieved; }
  [[nodiscard]] bool predecessors_achieved(int task) const;
  [[nodiscard]] bool alive(int robot) const { return snap_.robots[static_cast<std::size_t>(robot)].alive; }

  // Final: returns false when it already was achieved.
  bool mark_achieved(int task);
  // Every task believed achieved, in the order this robot learned it (only ever grows).
  [[nodiscard]] const std::vector<int>& achieved_in_order() const { return achieved_order_; }
  // The first entry of that order learned at `time` or later (snapshot().now when marked).
  [[nodiscard]] std::size_t achieved_since(double time) const;
  // The task is executed (or being gathered for) by `members` (robot ids); ignored once achieved.
  void mark_in_execution(int task, const std::vector<std::string>& members, double cost, double eta);
  void mark_in_execution(int task, const std::vector<int>& members, double cost, double eta);  // robot indices
  // Nobody executes it any more; ignored once achieved.
  void mark_open(int task);
  // When its coalition was last set (snapshot().now then), and one member out of it (its own
  // statuses say it is elsewhere); a coalition left empty is open again.
  [[nodiscard]] double coalition_time(int task) const { return coalition_at_[static_cast<std::size_t>(task)]; }
  void mark_left(int robot, int task);
  void set_commitment(int robot, int task) { snap_.robots[static_cast<std::size_t>(robot)].task = task; }
  // Presumed or known failed: out of every coalition; tasks left without members are open again.
  // Returns the tasks that lost it.
  std::vector<int> mark_failed(int robot);
  void mark_alive(int robot);  // heard again after a presumption

  // Duplicate suppression: true the first time (robot, seq) is seen. Reordered messages are
  // accepted if never seen and within the last kSeenWindow sequence numbers below the highest
  // heard from that robot; older ones count as duplicates. The window keeps memory bounded: a
  // robot never sees the unicasts a sender addresses to others, so its record of one sender
  // always has gaps. A fixed bit ring: O(1) and no allocation per message (on big teams every
  // robot checks every broadcast). 64, as IPsec's anti-replay window: transports keep one
  // sender's order to one receiver, so only duplicates and the gaps of its unicasts to others
  // fall inside, and the window fits beside the news in one cache line per robot.
  static constexpr std::size_t kSeenWindow = 64;
  bool first_time(int robot, std::uint64_t seq);

  // Resuming (docs/allocation.md): the newest execution state a member of the task's executing
  // coalition reported. keep_saved ignores one older than what is kept (a reordered status);
  // forget_saved drops it when an execution failed at `time`, so nobody resumes a failed
  // execution (and a status sent before the failure, arriving late, does not bring it back).
  // Every status of an executing robot reaches every robot: the kept strings are overwritten
  // in place (their capacity reused), not rebuilt.
  void keep_saved(int task, const std::string& state, const std::string& robot, double time);
  void forget_saved(int task, double time);
  [[nodiscard]] const SavedExecution& saved(int task) const { return saved_[static_cast<std::size_t>(task)]; }

 private:
  selection::BeliefSnapshot snap_;
  std::shared_ptr<const IdIndex> robot_index_;
  // What this robot keeps of each other one, in one cache line: on a team of n every robot
  // checks and applies n broadcasts a round, and the memory it touches per message is the cost.
  struct alignas(64) Peer {
    RobotNews news;
    std::uint64_t top{0};  // highest seq seen; bit (s % kSeenWindow) marks s in (top - window, top]
    std::array<std::uint64_t, kSeenWindow / 64> bits{};
  };
  static_assert(sizeof(Peer) == 64, "a robot's record is one cache line");
  std::vector<Peer> peers_;  // by robot index
  std::vector<int> achieved_order_;
  std::vector<double> achieved_at_;  // when each entry of achieved_order_ was learned
  std::vector<SavedExecution> saved_;  // by task index
  std::vector<double> coalition_at_;   // by task index
};

}  // namespace demir::agent
