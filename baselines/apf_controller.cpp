#include "baselines/apf_controller.hpp"

#include <algorithm>
#include <cmath>

namespace fb {

Command apfCommand(const ApfSettings& s, const Pose2& pose, const Vec2& target,
                   const std::vector<double>& lidar, const std::vector<double>& angles,
                   const CollisionWorld* world) {
  const Vec2 p = pose.position();
  Vec2 to_target = target - p;
  const double dist = to_target.norm();
  Vec2 force = dist > 1e-9 ? Vec2(s.k_att * to_target / dist) : Vec2(0.0, 0.0);
  // LiDAR returns push away along their ray, (1/d - 1/d0) / d^2 (Khatib's FIRAS function).
  Vec2 rep(0.0, 0.0);
  for (size_t i = 0; i < lidar.size(); ++i) {
    const double d = std::max(lidar[i], 0.05);
    if (d >= s.influence_m) continue;
    const double a = pose.theta + angles[i];
    rep -= (1.0 / d - 1.0 / s.influence_m) / (d * d) * Vec2(std::cos(a), std::sin(a));
  }
  if (!lidar.empty()) force += s.k_rep * rep / static_cast<double>(lidar.size());
  // The clearance field covers what the LiDAR's 120 degrees miss (the sides and the back).
  if (world) {
    const double r = s.robot_radius_m, h = 0.02, cap = s.influence_m + 0.1;
    const double c = world->clearance({p, r}, cap);
    if (c < s.influence_m) {
      const double gx = world->clearance({p + Vec2(h, 0), r}, cap) - world->clearance({p - Vec2(h, 0), r}, cap);
      const double gy = world->clearance({p + Vec2(0, h), r}, cap) - world->clearance({p - Vec2(0, h), r}, cap);
      Vec2 grad(gx, gy);
      if (grad.norm() > 1e-12) {
        grad.normalize();
        const double cc = std::max(c, 0.02);
        force += s.k_map * (1.0 / cc - 1.0 / s.influence_m) / (cc * cc) * grad;
      }
    }
  }
  const double desired = std::atan2(force.y(), force.x());
  const double err = wrapAngle(desired - pose.theta);
  Command cmd;
  cmd.w = s.k_w * err;
  cmd.v = s.v_max_mps * std::max(0.0, std::cos(err)) * std::min(1.0, force.norm() / s.k_att);
  return cmd;
}

ControlStatus progressStatus(const ApfSettings& s, const std::deque<Vec2>& h) {
  if (static_cast<int>(h.size()) < s.window) return ControlStatus::kOk;
  const double net = (h.back() - h.front()).norm();
  if (net >= s.stuck_m) return ControlStatus::kOk;
  double path = 0.0;
  for (size_t i = 1; i < h.size(); ++i) path += (h[i] - h[i - 1]).norm();
  return path > s.oscillation_ratio * s.stuck_m ? ControlStatus::kOscillating : ControlStatus::kStuck;
}

void ApfController::start(const EpisodeStart& st) {
  backend_ = st.model.settings().collision_backend;  // the evaluator's backend (--backend), not a fixed one
  reset(*st.view.map, st.view.pose, st.seed);
}

void ApfController::reset(const Map& map, const Pose2&, uint64_t) {
  world_ = makeCollisionWorld(backend_, map.obstacles);
  history_.clear();
}

ControlOutput ApfController::command(const LeaderView& view) {
  const Vec2 target = s_.waypoints || s_.path ? view.waypoint : view.map->goal.position;
  ControlOutput out;
  out.command = apfCommand(s_, view.pose, target, view.lidar_m, view.lidar_angles_rad, world_.get());
  history_.push_back(view.pose.position());
  if (static_cast<int>(history_.size()) > s_.window) history_.pop_front();
  out.status = progressStatus(s_, history_);
  return out;
}

}  // namespace fb
