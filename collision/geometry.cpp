#include "collision/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fb {

Vec2 toBoxFrame(const Box& box, const Vec2& p) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Vec2 d = p - box.center;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double boxSignedDistance(const Box& box, const Vec2& p) {
  const Vec2 q = toBoxFrame(box, p).cwiseAbs() - 0.5 * box.size;
  const Vec2 outside = q.cwiseMax(0.0);
  return outside.norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

BoxFrame boxFrame(const Box& box) {
  return {box.center, 0.5 * box.size, std::cos(box.yaw_rad), std::sin(box.yaw_rad)};
}

std::optional<double> rayBoxDistance(const Box& box, const Vec2& origin, const Vec2& dir,
                                     double max_range) {
  return rayBoxDistance(boxFrame(box), origin, dir, max_range);
}

std::optional<double> rayBoxDistance(const BoxFrame& box, const Vec2& origin, const Vec2& dir,
                                     double max_range) {
  const double c = box.c, s = box.s;
  const Vec2 p = origin - box.center;
  const Vec2 o{c * p.x() + s * p.y(), -s * p.x() + c * p.y()};  // as toBoxFrame computes it
  const Vec2 d{c * dir.x() + s * dir.y(), -s * dir.x() + c * dir.y()};
  const Vec2& h = box.half;
  double t_enter = 0.0, t_exit = max_range;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (o[i] < -h[i] || o[i] > h[i]) return std::nullopt;
      continue;
    }
    double t0 = (-h[i] - o[i]) / d[i], t1 = (h[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

std::pair<Vec2, Vec2> boxAabb(const Box& box) {
  const double c = std::abs(std::cos(box.yaw_rad)), s = std::abs(std::sin(box.yaw_rad));
  const Vec2 half{0.5 * (c * box.size.x() + s * box.size.y()),
                  0.5 * (s * box.size.x() + c * box.size.y())};
  return {box.center - half, box.center + half};
}

double pointAabbDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const Vec2 d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.norm();
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
bool onSegment(const Vec2& p, const Vec2& q, const Vec2& r) {
  return std::min(p.x(), r.x()) <= q.x() && q.x() <= std::max(p.x(), r.x()) &&
         std::min(p.y(), r.y()) <= q.y() && q.y() <= std::max(p.y(), r.y());
}
}  // namespace

bool segmentsIntersect(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const double d1 = cross(q1 - q0, p0 - q0), d2 = cross(q1 - q0, p1 - q0);
  const double d3 = cross(p1 - p0, q0 - p0), d4 = cross(p1 - p0, q1 - p0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && onSegment(q0, p0, q1)) return true;
  if (d2 == 0 && onSegment(q0, p1, q1)) return true;
  if (d3 == 0 && onSegment(p0, q0, p1)) return true;
  if (d4 == 0 && onSegment(p0, q1, p1)) return true;
  return false;
}

}  // namespace fb
