#include "world/path_guide.hpp"

#include <algorithm>
#include <limits>

#include "world/descriptors.hpp"

namespace fb {

bool PathGuide::buildFrom(const Map& map, const Vec2& start, double margin_m) {
  Map from = map;
  from.start.x = {start.x(), start.x()};
  from.start.y = {start.y(), start.y()};
  return build(from, margin_m);
}

bool PathGuide::build(const Map& map, double margin_m) {
  points_.clear();
  arc_.clear();
  ReferencePath path;
  DescriptorSettings wide;
  wide.margin_m = margin_m;
  try {
    path = referencePath(map, wide);
  } catch (const NoReferencePath&) {
    try {
      if (margin_m <= DescriptorSettings{}.margin_m) return false;
      path = referencePath(map);
    } catch (const NoReferencePath&) {
      return false;
    }
  }
  if (path.points.size() < 2) return false;
  points_ = path.points;
  arc_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i) arc_[i] = arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
  return true;
}

double PathGuide::project(const Vec2& p, double lo, double hi) const {
  lo = std::clamp(lo, 0.0, length());
  hi = std::clamp(hi, lo, length());
  double best_d = std::numeric_limits<double>::infinity(), best_s = lo;
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    if (arc_[i + 1] < lo || arc_[i] > hi) continue;
    const Vec2 a = points_[i], ab = points_[i + 1] - a;
    const double len = arc_[i + 1] - arc_[i];
    double t = len > 0 ? (p - a).dot(ab) / (len * len) : 0.0;
    // Only the part of the segment inside the window.
    t = std::clamp(t, std::max(0.0, (lo - arc_[i]) / std::max(len, 1e-12)), std::min(1.0, (hi - arc_[i]) / std::max(len, 1e-12)));
    const double d = (a + t * ab - p).squaredNorm();
    if (d < best_d) best_d = d, best_s = arc_[i] + t * len;
  }
  return best_s;
}

Vec2 PathGuide::at(double s) const {
  if (points_.empty()) return {0, 0};
  if (s <= 0) return points_.front();
  if (s >= length()) return points_.back();
  const size_t i = static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()) - 1;
  const double len = arc_[i + 1] - arc_[i];
  const double t = len > 0 ? (s - arc_[i]) / len : 0.0;
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

}  // namespace fb
