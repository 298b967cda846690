#pragma once
// Unicycle kinematics and the follower of SPEC section 3: a PD law on the virtual target behind
// the leader, fed the leader's pose through a communication delay.
#include <array>
#include <deque>

#include "collision/geometry.hpp"

namespace fb {

struct Pose2 {
  double x = 0.0, y = 0.0, theta = 0.0;  ///< [m], [m], heading [rad]
  Vec2 position() const { return {x, y}; }
};

/// A velocity command: linear [m/s] and angular [rad/s].
struct Command {
  double v = 0.0;
  double w = 0.0;
};

/// Exact integration of x' = v cos t, y' = v sin t, t' = w over dt with (v, w) held constant.
Pose2 integrateUnicycle(const Pose2& p, double v, double w, double dt);

/// The follower's gains and limits (paper eq. 9-10, Table 1).
struct FollowerSettings {
  double d_des_m = 0.90;          ///< distance of the virtual target behind the leader
  double kv_p = 0.8;              ///< proportional gain on e_x
  double kv_d = 0.1;              ///< derivative gain on e_x
  double kw_p = 1.4;              ///< proportional gain on atan(e_y / e_x)
  double kw_d = 0.1;              ///< derivative gain on the heading error
  double v_max_mps = 0.45;        ///< |v| limit
  double w_max_radps = 1.0;       ///< |w| limit
  int delay_decisions = 4;        ///< the leader pose it sees is this many decisions old
};

/// The virtual target P_des = p_L - d_des (cos t_L, sin t_L) (paper eq. 1).
Vec2 virtualTarget(const Pose2& leader, double d_des_m);

/// The PD follower (paper eq. 9-10). The error e = P_des - p_F is expressed in the follower's
/// frame; the heading error is e_t = atan(e_y / e_x) (the angle the P-term turns toward, which
/// keeps a target behind the follower reachable by reversing); derivatives are backward
/// differences over one control period, zero on the first call, and the heading error's
/// difference is taken modulo pi (atan's period).
class PdFollower {
 public:
  explicit PdFollower(FollowerSettings s = {}) : s_(s) {}
  void reset() { has_prev_ = false; }
  /// The saturated command for the follower at `self`, tracking the target of `leader_seen`.
  Command command(const Pose2& self, const Pose2& leader_seen, double dt_s);
  const FollowerSettings& settings() const { return s_; }
  /// Sets the derivative terms' memory for a prediction's start, where the true memory is not
  /// known: the errors at `self` tracking `leader_seen`, moved back by one physics step along the
  /// errors' change since `self_before` tracked `seen_before`, `steps` physics steps earlier
  /// (without an earlier sighting, steps 0: the current errors, so the first derivatives are 0).
  void prime(const Pose2& self, const Pose2& leader_seen, const Pose2& self_before, const Pose2& seen_before,
             int steps);
  /// The memory of the derivative terms (has_prev, e_x, e_t), for checkpoints.
  std::array<double, 3> state() const { return {has_prev_ ? 1.0 : 0.0, prev_ex_, prev_et_}; }
  void setState(const std::array<double, 3>& st) { has_prev_ = st[0] != 0.0, prev_ex_ = st[1], prev_et_ = st[2]; }

 private:
  /// e_x and the heading error e_t of `self` tracking `leader_seen`.
  std::array<double, 2> errors(const Pose2& self, const Pose2& leader_seen) const;
  FollowerSettings s_;
  bool has_prev_ = false;
  double prev_ex_ = 0.0, prev_et_ = 0.0;
};

/// The communication link: remembers the leader's pose at every physics step and serves the one
/// from `delay_steps` steps ago (the initial pose until that much history exists).
class PoseDelayLine {
 public:
  void reset(const Pose2& initial, int delay_steps);
  void push(const Pose2& p);
  const Pose2& delayed() const { return buffer_.front(); }
  int delaySteps() const { return delay_; }
  /// The remembered poses, oldest first (delaySteps() + 1 of them), for checkpoints.
  const std::deque<Pose2>& poses() const { return buffer_; }
  void restore(std::deque<Pose2> poses);

 private:
  std::deque<Pose2> buffer_;
  int delay_ = 0;
};

}  // namespace fb
