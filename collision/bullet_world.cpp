// Bullet backend: the boxes live in a btCollisionWorld (dynamic AABB tree broadphase). Rays use
// btCollisionWorld::rayTest against a triangle mesh of the boxes' side faces (Bullet's ray test
// against convex boxes goes through an iterative convex cast that misses grazing rays by
// centimetres; ray-triangle is exact); overlap uses contactTest; clearance asks the broadphase for the boxes
// whose bounds come within the cap, then runs Bullet's GJK (EPA for deep penetration) per box.
#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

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
        ray_dispatcher_(&config_),
        ray_world_(&ray_dispatcher_, &ray_broadphase_, &config_),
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
      world_.addCollisionObject(obj.get());
      shapes_.push_back(std::move(shape));
      objects_.push_back(std::move(obj));
    }
    world_.updateAabbs();
    query_.setCollisionShape(&query_sphere_);

    for (const Box& b : boxes_) {
      const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
      const double hx = 0.5 * b.size.x(), hy = 0.5 * b.size.y();
      btVector3 corner[4];
      const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        const double lx = sx[k] * hx, ly = sy[k] * hy;
        corner[k] = btVector3(b.center.x() + c * lx - s * ly, b.center.y() + s * lx + c * ly, 0.0);
      }
      for (int k = 0; k < 4; ++k) {
        const btVector3 a = corner[k], e = corner[(k + 1) % 4];
        const btVector3 lo(0, 0, -kHalfHeight), hi(0, 0, kHalfHeight);
        mesh_.addTriangle(a + lo, e + lo, e + hi);
        mesh_.addTriangle(a + lo, e + hi, a + hi);
      }
    }
    if (!boxes_.empty()) {
      mesh_shape_ = std::make_unique<btBvhTriangleMeshShape>(&mesh_, true);
      mesh_object_.setCollisionShape(mesh_shape_.get());
      ray_world_.addCollisionObject(&mesh_object_);
      ray_world_.updateAabbs();
    }
  }

  ~BulletWorld() override {
    for (auto& o : objects_) world_.removeCollisionObject(o.get());
    if (mesh_shape_) ray_world_.removeCollisionObject(&mesh_object_);
  }

  std::string_view backend() const override { return "bullet"; }

  double rayCast(const Vec2& origin, const Vec2& dir, double max_range) const override {
    const btVector3 from(origin.x(), origin.y(), 0.0);
    const btVector3 to(origin.x() + dir.x() * max_range, origin.y() + dir.y() * max_range, 0.0);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    ray_world_.rayTest(from, to, cb);
    if (!cb.hasHit()) return max_range;
    return cb.m_closestHitFraction * max_range;
  }

  double clearance(const Disc& disc, double cap) const override {
    struct Collect : btBroadphaseAabbCallback {
      std::vector<int>* out;
      bool process(const btBroadphaseProxy* proxy) override {
        out->push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject)->getUserIndex());
        return true;
      }
    } collect;
    candidates_.clear();
    collect.out = &candidates_;
    const double reach = disc.radius_m + (std::isfinite(cap) ? std::max(cap, 0.0) : 1e6);
    const btVector3 lo(disc.center.x() - reach, disc.center.y() - reach, -kHalfHeight);
    const btVector3 hi(disc.center.x() + reach, disc.center.y() + reach, kHalfHeight);
    world_.getBroadphase()->aabbTest(lo, hi, collect);

    double best = cap;
    query_sphere_.setUnscaledRadius(disc.radius_m);
    const btTransform sphere_tf = planarTransform(disc.center, 0.0);
    for (int i : candidates_) {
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
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  mutable btCollisionWorld world_;
  btCollisionDispatcher ray_dispatcher_;
  btDbvtBroadphase ray_broadphase_;
  mutable btCollisionWorld ray_world_;
  btTriangleMesh mesh_{true, false};
  std::unique_ptr<btBvhTriangleMeshShape> mesh_shape_;
  btCollisionObject mesh_object_;
  std::vector<std::unique_ptr<btBoxShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  mutable btSphereShape query_sphere_;
  mutable btCollisionObject query_;
  mutable std::vector<int> candidates_;
};

}  // namespace

std::unique_ptr<CollisionWorld> makeBulletWorld(std::vector<Box> boxes) {
  return std::make_unique<BulletWorld>(std::move(boxes));
}

}  // namespace fb
