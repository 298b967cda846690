#include "world/robots.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fb {

Pose2 integrateUnicycle(const Pose2& p, double v, double w, double dt) {
  Pose2 q;
  if (std::abs(w) < 1e-9) {
    q.x = p.x + v * dt * std::cos(p.theta);
    q.y = p.y + v * dt * std::sin(p.theta);
    q.theta = p.theta + w * dt;
  } else {
    const double th = p.theta + w * dt;
    q.x = p.x + v / w * (std::sin(th) - std::sin(p.theta));
    q.y = p.y - v / w * (std::cos(th) - std::cos(p.theta));
    q.theta = th;
  }
  q.theta = wrapAngle(q.theta);
  return q;
}

Vec2 virtualTarget(const Pose2& leader, double d) {
  return {leader.x - d * std::cos(leader.theta), leader.y - d * std::sin(leader.theta)};
}

std::array<double, 2> PdFollower::errors(const Pose2& self, const Pose2& leader_seen) const {
  const Vec2 e_world = virtualTarget(leader_seen, s_.d_des_m) - self.position();
  const double c = std::cos(self.theta), s = std::sin(self.theta);
  const double ex = c * e_world.x() + s * e_world.y();
  const double ey = -s * e_world.x() + c * e_world.y();
  double et = 0.0;
  if (ex != 0.0) {
    et = std::atan(ey / ex);
  } else if (ey != 0.0) {
    et = std::copysign(M_PI / 2, ey);
  }
  return {ex, et};
}

void PdFollower::prime(const Pose2& self, const Pose2& leader_seen, const Pose2& self_before, const Pose2& seen_before,
                       int steps) {
  const auto [ex, et] = errors(self, leader_seen);
  prev_ex_ = ex, prev_et_ = et, has_prev_ = true;
  if (steps <= 0) return;
  const auto [ex0, et0] = errors(self_before, seen_before);
  prev_ex_ = ex - (ex - ex0) / steps;
  prev_et_ = et - std::remainder(et - et0, M_PI) / steps;
}

Command PdFollower::command(const Pose2& self, const Pose2& leader_seen, double dt) {
  const auto [ex, et] = errors(self, leader_seen);
  double dex = 0.0, det = 0.0;
  if (has_prev_) {
    dex = (ex - prev_ex_) / dt;
    det = std::remainder(et - prev_et_, M_PI) / dt;
  }
  prev_ex_ = ex, prev_et_ = et, has_prev_ = true;
  Command cmd;
  cmd.v = std::clamp(s_.kv_p * ex + s_.kv_d * dex, -s_.v_max_mps, s_.v_max_mps);
  cmd.w = std::clamp(s_.kw_p * et + s_.kw_d * det, -s_.w_max_radps, s_.w_max_radps);
  return cmd;
}

void PoseDelayLine::reset(const Pose2& initial, int delay_steps) {
  delay_ = std::max(0, delay_steps);
  buffer_.assign(static_cast<size_t>(delay_) + 1, initial);
}

void PoseDelayLine::restore(std::deque<Pose2> poses) {
  if (poses.empty()) throw std::invalid_argument("a delay line holds at least one pose");
  buffer_ = std::move(poses);
  delay_ = static_cast<int>(buffer_.size()) - 1;
}

void PoseDelayLine::push(const Pose2& p) {
  buffer_.push_back(p);
  buffer_.pop_front();
}

}  // namespace fb
