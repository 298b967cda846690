#pragma once
// Pure-pursuit tracking of a Reeds-Shepp path with cusps (Coulter 1992, with the regulated
// speed of Macenski et al. 2023): the path is cut into forward and reverse segments at its cusps;
// each is tracked in its own direction, slowing near the cusp and in tight turns.
#include <vector>

#include "world/robots.hpp"

namespace fb {

struct TrackerSettings {
  double lookahead_m = 0.35;     ///< pure-pursuit lookahead distance
  double v_nominal_mps = 0.4;    ///< cruise speed
  double v_min_mps = 0.08;       ///< slowest speed while moving
  double slow_radius_m = 0.5;    ///< start slowing this far from a cusp or the path end
  double curvature_slow = 1.0;   ///< regulate: v <= v_nominal / (1 + k |kappa| * this)
  double switch_m = 0.06;        ///< a segment is done when its end is this close
  double w_max_radps = 1.0;
};

/// A dense path: poses with the direction of travel from each pose to the next.
struct TrackedPath {
  std::vector<Pose2> poses;
  std::vector<int> direction;  ///< +1 forward, -1 reverse (per pose; the last repeats)
};

/// Derives the direction of travel of each pose from its displacement to the next one.
TrackedPath withDirections(const std::vector<Pose2>& poses);

class PathTracker {
 public:
  explicit PathTracker(TrackerSettings s = {}) : s_(s) {}
  void setPath(TrackedPath path);
  /// The command toward the path from `pose`; `done` when the last segment's end is reached.
  Command command(const Pose2& pose);
  bool done() const { return done_; }
  /// Distance from `pose` to the nearest point of the current segment.
  double deviation(const Pose2& pose) const;
  int segment() const { return segment_; }
  int segments() const { return static_cast<int>(bounds_.size()); }

 private:
  TrackerSettings s_;
  TrackedPath path_;
  std::vector<std::pair<int, int>> bounds_;  ///< [first, last] pose index of each segment
  int segment_ = 0, progress_ = 0;
  bool done_ = true;
};

}  // namespace fb
