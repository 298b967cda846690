#pragma once
// Guidance along a map's reference path (world/descriptors.hpp: the shortest path of the
// leader's disc with a margin, from the start region through the gates in order to the goal),
// for leaders that are pointed along the route instead of at the next gate's midpoint, which in
// rooms with free-standing boxes may lie behind one. The leader's progress is the arc length of
// its nearest point on the path, followed within a window around the last progress so that a
// leg of the path on the other side of a wall is never taken for the one the leader is on.
#include <vector>

#include "world/map.hpp"

namespace fb {

class PathGuide {
 public:
  /// Computes the reference path of `map` keeping the leader's disc `margin_m` from the map, or,
  /// where no such path exists, the descriptors' 0.1 m. Returns false, and leaves the guide
  /// inactive, when the map has no path even then.
  bool build(const Map& map, double margin_m = 0.1);
  /// The same path, but from `start` instead of the start region's centre (the route of a robot
  /// standing there: in a wide start region the centre may lie on the other side of a box).
  bool buildFrom(const Map& map, const Vec2& start, double margin_m = 0.1);
  bool active() const { return !points_.empty(); }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  /// The arc length of the point of the path within arc lengths [lo, hi] nearest to p.
  double project(const Vec2& p, double lo, double hi) const;
  /// The point of the path at arc length s (clamped to the path).
  Vec2 at(double s) const;
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::vector<Vec2> points_;
  std::vector<double> arc_;  ///< arc length at each point
};

}  // namespace fb
