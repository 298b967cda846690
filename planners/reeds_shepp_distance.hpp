#pragma once
// The length of the shortest Reeds-Shepp path (Reeds & Shepp 1990), computed for speed.
//
// The planner asks for this distance hundreds of thousands of times per plan (RRT*'s k-nearest
// rule makes most of the tree a neighbour of every new state), and OMPL's solution spends most
// of its time in the sine and cosine of the heading change, which each of its 44 path words
// computes again, and in an arc tangent per word. Here the heading's sine and cosine are computed
// once, and each word first computes a part of its length that needs no arc tangent; a word
// that cannot beat the shortest length found so far (or a caller's `below`) is dropped before
// its arc tangents. The words and their feasibility tests are the paper's; the result equals
// OMPL's ReedsSheppStateSpace::distance to rounding (tests/test_controllers.cpp).
#include <array>
#include <limits>

namespace fb {

/// The shortest Reeds-Shepp path length, in units of the turning radius, from the origin with
/// heading 0 to (x, y) with heading `phi` (all in those units). When no path is shorter than
/// `below`, returns a value >= `below` (infinity when `below` is infinite, which never happens:
/// every goal has a path).
double reedsSheppLength(double x, double y, double phi,
                        double below = std::numeric_limits<double>::infinity());

/// A shortest Reeds-Shepp path as its segments, in units of the turning radius: each a left arc,
/// a straight line or a right arc, with its signed length (negative: driven backwards; an arc's
/// length is the angle it turns).
struct ReedsSheppSegments {
  enum class Kind { kLeft, kStraight, kRight };
  std::array<Kind, 5> kind{};
  std::array<double, 5> length{};
  int count = 0;  ///< 0 only if no word was found, which does not happen for a finite goal
};
/// The segments of the path whose length reedsSheppLength(x, y, phi) gives: the same word,
/// its lengths summing to that length up to rounding, ending at (x, y, phi).
ReedsSheppSegments reedsSheppPath(double x, double y, double phi);

/// The shortest Reeds-Shepp path length [m] between two poses for turning radius `rho` [m];
/// >= `below` [m] when none is shorter than `below`.
double reedsSheppDistance(double x1, double y1, double yaw1, double x2, double y2, double yaw2,
                          double rho, double below = std::numeric_limits<double>::infinity());

/// A start pose with its heading's cosine and sine, for a caller that measures from one pose
/// many times (a tree node): they must be std::cos(yaw) and std::sin(yaw).
struct HeadedPose {
  double x, y, yaw, c, s;
};
/// The same distance from a start whose heading's cosine and sine are given.
double reedsSheppDistance(const HeadedPose& from, double x2, double y2, double yaw2, double rho,
                          double below = std::numeric_limits<double>::infinity());

}  // namespace fb
