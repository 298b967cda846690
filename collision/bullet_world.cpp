// Bullet backend: the boxes live in a btCollisionWorld (dynamic AABB tree broadphase). Rays ask
// the broadphase once per query (a scan's whole fan) for the boxes within range, then run
// Bullet's slab test (btRayAabb, exact for a box) in each box's own frame; Bullet's ray test
// against convex boxes goes through an iterative convex cast that misses grazing rays by
// centimetres, and its triangle-mesh ray test, exact too, walks a BVH per ray at several times
// the cost. Overlap uses contactTest; clearance asks the broadphase for the boxes whose bounds
// come within the cap, then runs Bullet's GJK (EPA for deep penetration) on the boxes, nearest
// first by their exact distance, that could still be the nearest.
#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>
#include <cmath>

#include "collision/collision_world.hpp"

namespace fb {
namespace {

constexpr double kHalfHeight = 0.5;  // boxes are extruded to z in [-0.5, 0.5]

btTransform planarTransform(const Vec2& p, double yaw) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(p.x(), p.y(), 0.0));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
  return t;
}

class BulletWorld final : public CollisionWorld {
 public:
  explicit BulletWorld(std::vector<Box> boxes)
      : CollisionWorld(std::move(boxes)),
        dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &config_),
        query_sphere_(1.0) {
    shapes_.reserve(boxes_.size());
    objects_.reserve(boxes_.size());
    for (size_t i = 0; i < boxes_.size(); ++i) {
      const Box& b = boxes_[i];
      auto shape = std::make_unique<btBoxShape>(
          btVector3(0.5 * b.size.x(), 0.5 * b.size.y(), kHalfHeight));
      shape->setMargin(0.0);
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(shape.get());
      obj->setWorldTransform(planarTransform(b.center, b.yaw_rad));
      obj->setUserIndex(static_cast<int>(i));
      frames_.push_back(boxFrame(b));
      world_.addCollisionObject(obj.get());
      shapes_.push_back(std::move(shape));
      objects_.push_back(std::move(obj));
    }
    world_.updateAabbs();
    query_.setCollisionShape(&query_sphere_);
  }

  ~BulletWorld() override {
    for (auto& o : objects_) world_.removeCollisionObject(o.get());
  }

  std::string_view backend() const override { return "bullet"; }

  double rayCast(const Vec2& origin, const Vec2& dir, double max_range) const override {
    boxesNear(origin, max_range);
    return nearestHit(origin, dir, max_range);
  }

  void scan(const Vec2& origin, double heading_rad, const std::vector<double>& angles_rad, double max_range,
            std::vector<double>& out) const override {
    boxesNear(origin, max_range);
    for (size_t i = 0; i < angles_rad.size(); ++i) {
      const double a = heading_rad + angles_rad[i];
      out[i] = nearestHit(origin, Vec2{std::cos(a), std::sin(a)}, max_range);
    }
  }

  double clearance(const Disc& disc, double cap) const override {
    boxesNear(disc.center, disc.radius_m + (std::isfinite(cap) ? std::max(cap, 0.0) : 1e6));
    // The candidates nearest first by their exact distance. Bullet's GJK runs only on a box that
    // could still be the nearest: one inside the disc, or whose exact distance comes within
    // kPrune_m of the best so far. GJK agrees with the exact distance to far less than that
    // (1e-6: CollisionAgreement), so a box passed over could not have lowered the minimum, and
    // the result is the one GJK on every candidate gives, to the bit.
    order_.clear();
    for (int i : candidates_) order_.push_back({outsideDistance(frames_[i], disc.center) - disc.radius_m, i});
    std::sort(order_.begin(), order_.end());
    double best = cap;
    query_sphere_.setUnscaledRadius(disc.radius_m);
    const btTransform sphere_tf = planarTransform(disc.center, 0.0);
    for (const auto& [bound, i] : order_) {
      if (bound > 0 && bound >= best + kPrune_m) break;
      btVoronoiSimplexSolver simplex;
      btGjkEpaPenetrationDepthSolver epa;
      btGjkPairDetector gjk(&query_sphere_, shapes_[i].get(), &simplex, &epa);
      btGjkPairDetector::ClosestPointInput input;
      input.m_transformA = sphere_tf;
      input.m_transformB = objects_[i]->getWorldTransform();
      btPointCollector result;
      gjk.getClosestPoints(input, result, nullptr);
      if (result.m_hasResult) best = std::min(best, static_cast<double>(result.m_distance));
    }
    return best;
  }

  bool overlaps(const Disc& disc) const override {
    struct AnyContact : btCollisionWorld::ContactResultCallback {
      bool hit = false;
      btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                               const btCollisionObjectWrapper*, int, int) override {
        if (cp.getDistance() <= 0.0) hit = true;
        return 0;
      }
    } cb;
    query_sphere_.setUnscaledRadius(disc.radius_m);
    query_.setWorldTransform(planarTransform(disc.center, 0.0));
    world_.contactTest(&query_, cb);
    return cb.hit;
  }

 private:
  /// The boxes whose bounds come within `reach` of `p` (the broadphase's answer) into candidates_.
  void boxesNear(const Vec2& p, double reach) const {
    struct Collect : btBroadphaseAabbCallback {
      std::vector<int>* out;
      bool process(const btBroadphaseProxy* proxy) override {
        out->push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject)->getUserIndex());
        return true;
      }
    } collect;
    candidates_.clear();
    collect.out = &candidates_;
    const btVector3 lo(p.x() - reach, p.y() - reach, -kHalfHeight), hi(p.x() + reach, p.y() + reach, kHalfHeight);
    world_.getBroadphase()->aabbTest(lo, hi, collect);
  }

  /// The nearest hit of the ray among candidates_ (max_range when none), each box's slab test in
  /// its own frame, where the ray runs from the origin to max_range along `dir`.
  double nearestHit(const Vec2& origin, const Vec2& dir, double max_range) const {
    btScalar best = 1.0;  // as a fraction of max_range
    for (int i : candidates_) {
      const BoxFrame& b = frames_[i];
      const Vec2 o = origin - b.center;
      const btVector3 from(b.c * o.x() + b.s * o.y(), -b.s * o.x() + b.c * o.y(), 0.0);
      const btVector3 d(max_range * (b.c * dir.x() + b.s * dir.y()), max_range * (-b.s * dir.x() + b.c * dir.y()), 0.0);
      const btVector3 half(b.half.x(), b.half.y(), kHalfHeight);
      btScalar param = best;
      btVector3 normal;
      if (btRayAabb(from, from + d, -half, half, param, normal)) best = std::min(best, param);
    }
    return best * max_range;
  }

  static constexpr double kPrune_m = 1e-3;
  /// The distance from `p` to the box when `p` lies outside it (0 inside): exact, in its frame.
  static double outsideDistance(const BoxFrame& b, const Vec2& p) {
    const Vec2 o = p - b.center;
    const Vec2 local{std::abs(b.c * o.x() + b.s * o.y()), std::abs(-b.s * o.x() + b.c * o.y())};
    return (local - b.half).cwiseMax(0.0).norm();
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  mutable btCollisionWorld world_;
  std::vector<std::unique_ptr<btBoxShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  mutable btSphereShape query_sphere_;
  mutable btCollisionObject query_;
  std::vector<BoxFrame> frames_;  ///< each box with its yaw's sine and cosine, for rays in its frame
  mutable std::vector<int> candidates_;
  mutable std::vector<std::pair<double, int>> order_;  ///< clearance's candidates by exact distance
};

}  // namespace

std::unique_ptr<CollisionWorld> makeBulletWorld(std::vector<Box> boxes) {
  return std::make_unique<BulletWorld>(std::move(boxes));
}

}  // namespace fb
