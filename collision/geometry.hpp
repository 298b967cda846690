#pragma once
// Planar shapes and exact closed-form geometry on them. The collision backends answer the same
// questions through Bullet and FCL; these functions are the hand-checkable reference.
#include <Eigen/Core>
#include <optional>

namespace fb {

using Vec2 = Eigen::Vector2d;

/// An obstacle: a rectangle with centre [m], full size (x, y) [m] and yaw [rad].
struct Box {
  Vec2 center{0.0, 0.0};
  Vec2 size{1.0, 1.0};
  double yaw_rad = 0.0;
};

/// A robot footprint: a disc with centre [m] and radius [m].
struct Disc {
  Vec2 center{0.0, 0.0};
  double radius_m = 0.0;
};

/// The point `p` expressed in the box's own frame (origin at its centre, axes along its sides).
Vec2 toBoxFrame(const Box& box, const Vec2& p);

/// Signed distance [m] from point `p` to the box: positive outside, negative inside.
double boxSignedDistance(const Box& box, const Vec2& p);

/// A box with the sine and cosine of its yaw computed once, for repeated queries.
struct BoxFrame {
  Vec2 center{0.0, 0.0};
  Vec2 half{0.5, 0.5};  ///< half the size
  double c = 1.0, s = 0.0;  ///< cos and sin of the yaw
};
BoxFrame boxFrame(const Box& box);

/// Distance [m] along the unit direction `dir` from `origin` to the box's boundary, if the ray
/// hits it within `max_range`. An origin inside the box hits at distance 0.
std::optional<double> rayBoxDistance(const Box& box, const Vec2& origin, const Vec2& dir,
                                     double max_range);
/// The same on a BoxFrame (bit for bit the same result).
std::optional<double> rayBoxDistance(const BoxFrame& box, const Vec2& origin, const Vec2& dir,
                                     double max_range);

/// Axis-aligned bounding box (min, max corners) of a box.
std::pair<Vec2, Vec2> boxAabb(const Box& box);

/// Euclidean distance from point `p` to an axis-aligned rectangle [lo, hi] (0 inside).
double pointAabbDistance(const Vec2& p, const Vec2& lo, const Vec2& hi);

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// Whether segment p0-p1 crosses segment q0-q1 (proper or touching intersection).
bool segmentsIntersect(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1);

}  // namespace fb
