#pragma once
// The CollisionWorld interface: three queries over a set of static planar boxes, answered by a
// backend chosen by name ("bullet" or "fcl"). Robots are discs in the plane z = 0; boxes are
// extruded vertically so the 3-D libraries see walls.
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collision/geometry.hpp"

namespace fb {

/// Static obstacles and the queries the world, the sensors and the planners ask of them.
/// Queries are const but a backend may keep scratch state: use one instance per thread.
class CollisionWorld {
 public:
  virtual ~CollisionWorld() = default;

  /// The backend's name as accepted by makeCollisionWorld.
  virtual std::string_view backend() const = 0;

  /// Distance [m] from `origin` along the unit vector `dir` to the first obstacle surface, or
  /// `max_range` when nothing is hit within it. `origin` must lie outside every obstacle.
  virtual double rayCast(const Vec2& origin, const Vec2& dir, double max_range) const = 0;

  /// Signed distance [m] from the disc's rim to the nearest obstacle: positive when clear,
  /// negative by the penetration depth when overlapping. Values above `cap` may be returned as
  /// `cap` (a bound lets the backend skip far obstacles).
  virtual double clearance(const Disc& disc,
                           double cap = std::numeric_limits<double>::infinity()) const = 0;

  /// Whether the disc overlaps (touches) any obstacle.
  virtual bool overlaps(const Disc& disc) const = 0;

  /// A fan of rays from `origin` at `angles_rad` relative to `heading_rad`; writes one range [m]
  /// per angle into `out` (same size as `angles_rad`).
  virtual void scan(const Vec2& origin, double heading_rad, const std::vector<double>& angles_rad,
                    double max_range, std::vector<double>& out) const;

  const std::vector<Box>& boxes() const { return boxes_; }

 protected:
  explicit CollisionWorld(std::vector<Box> boxes) : boxes_(std::move(boxes)) {}
  std::vector<Box> boxes_;
};

/// The names makeCollisionWorld accepts.
std::vector<std::string> collisionBackends();

/// Builds a backend by name over the given boxes. Throws std::invalid_argument for an unknown
/// name (the message lists the known ones).
std::unique_ptr<CollisionWorld> makeCollisionWorld(std::string_view backend,
                                                   std::vector<Box> boxes);

std::unique_ptr<CollisionWorld> makeBulletWorld(std::vector<Box> boxes);
std::unique_ptr<CollisionWorld> makeFclWorld(std::vector<Box> boxes);

}  // namespace fb
