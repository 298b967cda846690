#pragma once
// A recovery behaviour for a shielded leader, after Nav2's recoveries: when the
// leader's progress along the map's reference path stalls (the shield's livelocks: turns on the
// spot that alternate, or no candidate that lasts), it drives a pure-pursuit tracker along that
// path until it has gained some ground, then hands back to the network. The shield still vets
// every recovery command with the same prediction of the follower.
#include "world/map.hpp"
#include "world/path_guide.hpp"
#include "world/robots.hpp"

namespace fb {

struct RecoverySettings {
  bool on = false;
  int after = 25;           ///< decisions without stall_m of progress that make a stall (5 s)
  int drive = 25;           ///< decisions the tracker drives at most per recovery (5 s)
  double stall_m = 0.3;     ///< progress along the path that counts as moving on [m]
  double gain_m = 1.0;      ///< progress past the stall that ends a recovery early [m]
  double lookahead_m = 0.8; ///< the tracker's target: this far ahead of the leader's progress
  double speed_mps = 0.3;   ///< the tracker's cruise speed (below the follower's 0.45 m/s)
  double k_w = 1.5;         ///< heading gain [1/s]
  bool reverse = true;      ///< back toward a target behind the leader instead of turning
  double margin_m = 0.2;    ///< the path's clearance beyond the leader's radius where it can [m]
};

/// Progress along the reference path, the stall rule and the tracker. Copyable, so that a
/// prediction can run on a copy.
class StallRecovery {
 public:
  explicit StallRecovery(RecoverySettings s = {}) : s_(s) {}
  /// Builds the map's path when the recovery is on or `track` asks for the progress alone;
  /// false (no recovery and no progress for the episode) where the map has none.
  bool reset(const Map& map, const Pose2& leader, bool track = false);
  /// Updates the progress with the leader's pose after a decision and, with the recovery on,
  /// starts or ends a recovery.
  void observe(const Pose2& leader);
  /// Whether the progress is tracked this episode (the map's path was built).
  bool tracking() const { return guide_.active(); }
  /// The progress a leader at `leader` would have, looking at most `reach_m` ahead of the
  /// current progress (and 0.5 m behind it).
  double progressAt(const Pose2& leader, double reach_m) const;
  double pathLength() const { return guide_.length(); }
  bool recovering() const { return left_ > 0; }
  /// The tracker's command at the leader's pose, toward the path lookahead_m ahead of progress.
  Command command(const Pose2& leader) const;
  double progress() const { return s_now_; }
  const RecoverySettings& settings() const { return s_; }

 private:
  RecoverySettings s_;
  PathGuide guide_;
  double s_now_ = 0.0;   ///< arc length of the leader's nearest path point
  double mark_ = 0.0;    ///< progress when the stall clock last restarted
  int since_ = 0;        ///< decisions since then
  int left_ = 0;         ///< decisions the running recovery may still drive
  double target_ = 0.0;  ///< progress that ends the running recovery
};

}  // namespace fb
