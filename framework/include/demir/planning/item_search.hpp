#pragma once
// Looking for an item that is not where it was believed (knocked away unseen, or creeping), with
// the robot's own IR sensors only: an Archimedean spiral around the last known position, inside
// the arena, and every IR return that the walls or the scenario's obstacles do not explain is a
// candidate for the gripper to try. A candidate where the grip does not take (another item, a
// robot) is rejected and the spiral resumes; the search is exhausted at the end of the spiral or
// after `max_candidates` tries. Header-only so that each task-type plugin carries its own copy.
#include <demir/control/go_to_pose.hpp>
#include <demir/interfaces/task_type.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace demir::planning {

struct ItemSearchOptions {
  double radius{1.0};     // m, the spiral's outer radius around the last known position
  double pitch{0.25};     // m between laps: under twice the side sensors' reach from the centre (2 × 0.135)
  double speed{0.075};    // m/s, slower than travel, so that the IR sees an item before the bumper does
  int max_candidates{30}; // IR returns tried with the gripper before giving up
  double ir_range{0.1};   // m, the IR sensors' range from the rim (readings below it see something)
};

class ItemSearch {
 public:
  enum class Result { searching, candidate, exhausted };

  ItemSearch(Vec2 centre, const Scenario& scenario, double robot_radius, double item_radius,
             control::GoToPoseOptions drive, ItemSearchOptions options = {})
      : scenario_(&scenario), robot_radius_(robot_radius), item_radius_(item_radius), opt_(options) {
    drive.max_speed = std::min(drive.max_speed, opt_.speed);
    drive.tolerance = 0.03;
    drive.avoid_off_radius = 0.0;  // the waypoints are not targets: steer round whatever is there
    drive.slow_radius = 0.02;      // nor stops: pass them at speed
    drive_ = drive;
    plan(centre);
  }

  // One tick: drives along the spiral, or stops with a candidate (candidate()) to try.
  Result step(ExecutionContext& ctx) {
    const RobotState& s = ctx.state();
    if (tried_ >= opt_.max_candidates) return Result::exhausted;
    if (const auto c = sighting(s)) {
      candidate_ = *c;
      ++tried_;
      ctx.command({});
      return Result::candidate;
    }
    if (leg_ < 0.0 && !path_.empty()) leg_ = distance(s.pose.position, path_[0]);
    while (next_ < path_.size()) {
      const double d = distance(s.pose.position, path_[next_]);
      // A waypoint the robot cannot reach (another robot parked there) is given up after a while.
      if (d > 0.05 && on_waypoint_ < 3.0 + 2.0 * leg_ / drive_.max_speed) break;
      ++next_;
      on_waypoint_ = 0.0;
      if (next_ < path_.size()) leg_ = distance(s.pose.position, path_[next_]);
    }
    if (next_ >= path_.size()) {
      ctx.command({});
      return Result::exhausted;
    }
    on_waypoint_ += ctx.dt();
    if (!go_) go_.emplace(path_[next_], std::nullopt, drive_);
    else go_->retarget(path_[next_]);
    ctx.command(go_->step(s));
    return Result::searching;
  }

  // The gripper did not take at `p`: what the IR sees there is something else.
  void reject(Vec2 p) { rejected_.push_back(p); }
  [[nodiscard]] Vec2 candidate() const { return candidate_; }
  [[nodiscard]] int tried() const { return tried_; }
  [[nodiscard]] const std::vector<Vec2>& path() const { return path_; }
  [[nodiscard]] std::size_t next_waypoint() const { return next_; }

  // Where the IR sensors facing forward (within ±0.8 rad) see an item's centre nearest to `near`,
  // if within `within` of it: sharpens a believed position on the last few centimetres.
  [[nodiscard]] static std::optional<Vec2> seen_near(const RobotState& s, double robot_radius, double item_radius,
                                                     double ir_range, Vec2 near, double within) {
    std::optional<Vec2> best;
    double best_d = within;
    for (std::size_t i = 0; i < s.proximity.size() && i < s.proximity_angles.size(); ++i) {
      if (std::abs(s.proximity_angles[i]) > 0.8 || !(s.proximity[i] < ir_range - 1e-3)) continue;
      const Vec2 c = centre_of(s, i, robot_radius, item_radius);
      const double d = distance(c, near);
      if (d < best_d) best_d = d, best = c;
    }
    return best;
  }

 private:
  static Vec2 centre_of(const RobotState& s, std::size_t i, double robot_radius, double item_radius) {
    const double a = s.pose.heading + s.proximity_angles[i];
    return s.pose.position + Vec2{std::cos(a), std::sin(a)} * (robot_radius + s.proximity[i] + item_radius);
  }

  void plan(Vec2 c) {
    const double margin = robot_radius_ + 0.04;
    const Vec2 A = scenario_->arena;
    // From just outside the spot where the grip failed: the robot stands there already.
    for (double th = 2.0 * M_PI * (robot_radius_ + item_radius_) / opt_.pitch;;) {
      const double r = opt_.pitch * th / (2.0 * M_PI);
      if (r > opt_.radius) break;
      const Vec2 p = c + Vec2{std::cos(th), std::sin(th)} * r;
      if (p.x() > margin && p.y() > margin && p.x() < A.x() - margin && p.y() < A.y() - margin && !in_obstacle(p, margin))
        path_.push_back(p);
      th += 0.08 / std::max(r, 0.08);  // ≈ 8 cm of arc between waypoints
    }
  }

  [[nodiscard]] bool in_obstacle(Vec2 p, double inflate) const {
    for (const auto& o : scenario_->obstacles) {
      const Vec2 d = p - o.center;
      const double c = std::cos(-o.heading), s = std::sin(-o.heading);
      const Vec2 local{c * d.x() - s * d.y(), s * d.x() + c * d.y()};
      if (std::abs(local.x()) <= o.size.x() / 2 + inflate && std::abs(local.y()) <= o.size.y() / 2 + inflate) return true;
    }
    return false;
  }

  // An IR return that is neither a wall nor a known obstacle nor an already rejected spot.
  [[nodiscard]] std::optional<Vec2> sighting(const RobotState& s) const {
    const Vec2 A = scenario_->arena;
    std::optional<Vec2> best;
    double nearest = 1e9;
    for (std::size_t i = 0; i < s.proximity.size() && i < s.proximity_angles.size(); ++i) {
      if (!(s.proximity[i] < opt_.ir_range - 1e-3)) continue;
      const double a = s.pose.heading + s.proximity_angles[i];
      const Vec2 hit = s.pose.position + Vec2{std::cos(a), std::sin(a)} * (robot_radius_ + s.proximity[i]);
      constexpr double kSkin = 0.015;  // m: a return this close to a wall or an obstacle is that
      if (scenario_->walls && (hit.x() < kSkin || hit.y() < kSkin || hit.x() > A.x() - kSkin || hit.y() > A.y() - kSkin)) continue;
      if (in_obstacle(hit, kSkin)) continue;
      const Vec2 c = centre_of(s, i, robot_radius_, item_radius_);
      if (std::any_of(rejected_.begin(), rejected_.end(), [&](const Vec2& r) { return distance(r, c) < 0.05; })) continue;
      if (s.proximity[i] < nearest) nearest = s.proximity[i], best = c;
    }
    return best;
  }

  const Scenario* scenario_;
  double robot_radius_;
  double item_radius_;
  ItemSearchOptions opt_;
  control::GoToPoseOptions drive_;
  std::vector<Vec2> path_;
  std::size_t next_{0};
  double on_waypoint_{0.0};
  double leg_{-1.0};  // m, length of the leg to the current waypoint (-1: not started)
  std::vector<Vec2> rejected_;
  Vec2 candidate_{Vec2::Zero()};
  int tried_{0};
  std::optional<control::GoToPose> go_;
};

}  // namespace demir::planning
