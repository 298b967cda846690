#include "planners/path_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fb {

TrackedPath withDirections(const std::vector<Pose2>& poses) {
  TrackedPath p;
  p.poses = poses;
  p.direction.assign(poses.size(), 1);
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    const Vec2 d = poses[i + 1].position() - poses[i].position();
    const double along = d.x() * std::cos(poses[i].theta) + d.y() * std::sin(poses[i].theta);
    p.direction[i] = along >= 0 ? 1 : -1;
  }
  if (poses.size() >= 2) p.direction.back() = p.direction[poses.size() - 2];
  return p;
}

void PathTracker::setPath(TrackedPath path) {
  path_ = std::move(path);
  bounds_.clear();
  segment_ = progress_ = 0;
  done_ = path_.poses.size() < 2;
  if (done_) return;
  int start = 0;
  const int n = static_cast<int>(path_.poses.size());
  for (int i = 1; i < n - 1; ++i) {
    if (path_.direction[i] != path_.direction[i - 1]) {
      bounds_.push_back({start, i});
      start = i;
    }
  }
  bounds_.push_back({start, n - 1});
  progress_ = bounds_[0].first;
}

double PathTracker::deviation(const Pose2& pose) const {
  if (done_ || bounds_.empty()) return 0.0;
  const auto [a, b] = bounds_[segment_];
  double best = std::numeric_limits<double>::infinity();
  for (int i = a; i <= b; ++i) best = std::min(best, (path_.poses[i].position() - pose.position()).norm());
  return best;
}

Command PathTracker::command(const Pose2& pose) {
  if (done_) return {};
  auto [a, b] = bounds_[segment_];
  const Vec2 p = pose.position();
  // Segment change at a cusp: when its end is near.
  while ((path_.poses[b].position() - p).norm() < s_.switch_m) {
    if (segment_ + 1 >= static_cast<int>(bounds_.size())) {
      done_ = true;
      return {};
    }
    ++segment_;
    std::tie(a, b) = bounds_[segment_];
    progress_ = a;
  }
  // Progress along the segment never goes back: nearest pose ahead of the last one.
  int nearest = std::max(progress_, a);
  double best = std::numeric_limits<double>::infinity();
  for (int i = nearest; i <= b; ++i) {
    const double d = (path_.poses[i].position() - p).norm();
    if (d < best) best = d, nearest = i;
  }
  progress_ = nearest;
  int look = nearest;
  while (look < b && (path_.poses[look].position() - p).norm() < s_.lookahead_m) ++look;
  const int dir = path_.direction[a];
  const Vec2 d = path_.poses[look].position() - p;
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const double x = c * d.x() + sn * d.y(), y = -sn * d.x() + c * d.y();
  const double L2 = std::max(x * x + y * y, 1e-6);
  const double kappa = 2.0 * y / L2;  // the arc tangent to the heading through the lookahead point
  double to_end = 0.0;
  for (int i = nearest; i < b; ++i) to_end += (path_.poses[i + 1].position() - path_.poses[i].position()).norm();
  double v = s_.v_nominal_mps / (1.0 + s_.curvature_slow * std::abs(kappa));
  if (to_end < s_.slow_radius_m) v = std::max(s_.v_min_mps, v * to_end / s_.slow_radius_m);
  v = std::max(v, s_.v_min_mps);
  // Heading far off the segment's direction (after a cusp): turn first.
  const double along = dir > 0 ? x : -x;
  Command cmd;
  cmd.v = dir * v;
  cmd.w = std::clamp(cmd.v * kappa, -s_.w_max_radps, s_.w_max_radps);
  if (along < 0 && std::abs(y) > 0.05) cmd.v = dir * s_.v_min_mps;
  return cmd;
}

}  // namespace fb
