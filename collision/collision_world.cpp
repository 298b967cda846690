#include "collision/collision_world.hpp"

#include <cmath>
#include <stdexcept>

namespace fb {

void CollisionWorld::scan(const Vec2& origin, double heading_rad,
                          const std::vector<double>& angles_rad, double max_range,
                          std::vector<double>& out) const {
  for (size_t i = 0; i < angles_rad.size(); ++i) {
    const double a = heading_rad + angles_rad[i];
    out[i] = rayCast(origin, Vec2{std::cos(a), std::sin(a)}, max_range);
  }
}

std::vector<std::string> collisionBackends() { return {"bullet", "fcl"}; }

std::unique_ptr<CollisionWorld> makeCollisionWorld(std::string_view backend,
                                                   std::vector<Box> boxes) {
  if (backend == "bullet") return makeBulletWorld(std::move(boxes));
  if (backend == "fcl") return makeFclWorld(std::move(boxes));
  throw std::invalid_argument("unknown collision backend '" + std::string(backend) +
                              "' (known: bullet, fcl)");
}

}  // namespace fb
