#include <demir/agent/beliefs.hpp>

#include <algorithm>

namespace demir::agent {

namespace {
// The team's ids by position, or nullptr when `index` is not exactly that.
std::shared_ptr<const IdIndex> team_index(const Team& team, std::shared_ptr<const IdIndex> index) {
  if (!index || index->size() != team.robots.size()) return nullptr;
  for (std::size_t i = 0; i < team.robots.size(); ++i)
    if (index->id(static_cast<int>(i)) != team.robots[i].id) return nullptr;
  return index;
}
}  // namespace

Beliefs::Beliefs(const Mission& mission, const Team& team, const std::string& self,
                 const selection::CostOracle& costs, std::shared_ptr<const IdIndex> shared)
    : robot_index_(team_index(team, std::move(shared))) {
  if (!robot_index_) {
    auto own = std::make_shared<IdIndex>();
    for (const auto& r : team.robots) own->add(r.id);  // team ids are unique (validated): index = position
    robot_index_ = std::move(own);
  }
  snap_.mission = &mission;
  snap_.costs = &costs;
  snap_.tasks.resize(mission.size());
  saved_.resize(mission.size());
  coalition_at_.resize(mission.size(), 0.0);
  for (std::size_t i = 0; i < mission.size(); ++i) snap_.tasks[i].reqno = mission.tasks()[i].reqno();
  for (const auto& r : team.robots) {
    selection::RobotBelief b;
    b.id = r.id;
    b.capabilities = r.capabilities;
    snap_.robots.push_back(std::move(b));
    auto& n = peers_.emplace_back().news;
    if (r.start) n.position = r.start->position, n.known_position = true;
  }
  snap_.team_version = 1;  // the team is fixed for the agent's life
  snap_.alive_version = 1;
  snap_.self = robot_index(self);
  if (const auto* spec = team.find(self)) snap_.curcs = spec->capacity;
}

bool Beliefs::predecessors_achieved(int task) const {
  for (int p : mission().predecessors()[static_cast<std::size_t>(task)])
    if (!achieved(p)) return false;
  return true;
}

bool Beliefs::mark_achieved(int t) {
  auto& b = task(t);
  if (b.state() == TaskState::achieved) return false;
  for (int r : b.coalition)
    if (snap_.robots[static_cast<std::size_t>(r)].task == t) snap_.robots[static_cast<std::size_t>(r)].task = -1;
  b.precinfo.state = TaskState::achieved;
  b.coalition.clear();
  achieved_order_.push_back(t);
  achieved_at_.push_back(snap_.now);
  return true;
}

std::size_t Beliefs::achieved_since(double time) const {
  return static_cast<std::size_t>(std::lower_bound(achieved_at_.begin(), achieved_at_.end(), time) - achieved_at_.begin());
}

void Beliefs::mark_in_execution(int t, const std::vector<std::string>& members, double cost, double eta) {
  std::vector<int> robots;
  robots.reserve(members.size());
  for (const auto& m : members)
    if (const int r = robot_index(m); r >= 0) robots.push_back(r);
  mark_in_execution(t, robots, cost, eta);
}

void Beliefs::mark_in_execution(int t, const std::vector<int>& members, double cost, double eta) {
  auto& b = task(t);
  if (b.state() == TaskState::achieved) return;
  b.precinfo.state = TaskState::in_execution;
  b.precinfo.execution_cost = cost;
  b.precinfo.estimated_achievement_time = eta;
  coalition_at_[static_cast<std::size_t>(t)] = snap_.now;
  b.coalition.clear();
  for (const int r : members) {
    if (!alive(r)) continue;
    b.coalition.push_back(r);
    snap_.robots[static_cast<std::size_t>(r)].task = t;
  }
  std::sort(b.coalition.begin(), b.coalition.end());
  if (b.coalition.empty()) mark_open(t);
}

void Beliefs::mark_open(int t) {
  auto& b = task(t);
  if (b.state() == TaskState::achieved) return;
  for (int r : b.coalition)
    if (snap_.robots[static_cast<std::size_t>(r)].task == t) snap_.robots[static_cast<std::size_t>(r)].task = -1;
  b.precinfo = PrecInfo{};
  b.coalition.clear();
}

void Beliefs::mark_left(int robot, int t) {
  auto& c = task(t).coalition;
  const auto it = std::find(c.begin(), c.end(), robot);
  if (it == c.end()) return;
  c.erase(it);
  if (snap_.robots[static_cast<std::size_t>(robot)].task == t) snap_.robots[static_cast<std::size_t>(robot)].task = -1;
  if (c.empty()) mark_open(t);
}

void Beliefs::mark_alive(int robot) {
  auto& r = snap_.robots[static_cast<std::size_t>(robot)];
  if (!r.alive) r.alive = true, ++snap_.alive_version;
}

std::vector<int> Beliefs::mark_failed(int robot) {
  if (snap_.robots[static_cast<std::size_t>(robot)].alive) ++snap_.alive_version;
  snap_.robots[static_cast<std::size_t>(robot)].alive = false;
  snap_.robots[static_cast<std::size_t>(robot)].task = -1;
  std::vector<int> lost;
  for (std::size_t t = 0; t < snap_.tasks.size(); ++t) {
    auto& c = snap_.tasks[t].coalition;
    const auto it = std::find(c.begin(), c.end(), robot);
    if (it == c.end()) continue;
    c.erase(it);
    lost.push_back(static_cast<int>(t));
    if (c.empty()) mark_open(static_cast<int>(t));
  }
  return lost;
}

void Beliefs::keep_saved(int t, const std::string& state, const std::string& robot, double time) {
  auto& kept = saved_[static_cast<std::size_t>(t)];
  if (time < kept.time) return;
  kept.state = state;
  kept.robot = robot;
  kept.time = time;
}

void Beliefs::forget_saved(int t, double time) {
  auto& kept = saved_[static_cast<std::size_t>(t)];
  kept = {{}, {}, std::max(kept.time, time)};
}

bool Beliefs::first_time(int robot, std::uint64_t seq) {
  if (robot < 0 || seq == 0) return false;
  auto& s = peers_[static_cast<std::size_t>(robot)];
  auto bit = [&s](std::uint64_t q) -> std::uint64_t& { return s.bits[(q % kSeenWindow) / 64]; };
  auto mask = [](std::uint64_t q) { return std::uint64_t{1} << (q % 64); };
  if (seq + kSeenWindow <= s.top) return false;  // older than the window: treated as seen
  if (seq > s.top) {
    // Slide the window: the slots of top+1 .. seq now stand for new numbers, none seen yet.
    if (seq - s.top >= kSeenWindow) {
      s.bits.fill(0);
    } else {
      // Clear top+1 .. seq-1 word by word (a sender's unicasts to others leave gaps).
      for (std::uint64_t q = s.top + 1; q < seq;) {
        const std::uint64_t in_word = std::min<std::uint64_t>(64 - q % 64, seq - q);
        const std::uint64_t bits = in_word == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << in_word) - 1) << (q % 64);
        bit(q) &= ~bits;
        q += in_word;
      }
    }
    s.top = seq;
    bit(seq) |= mask(seq);
    return true;
  }
  if (bit(seq) & mask(seq)) return false;
  bit(seq) |= mask(seq);
  return true;
}

}  // namespace demir::agent
