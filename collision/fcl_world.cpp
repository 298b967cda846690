// FCL backend: boxes and the query disc are fcl::Boxd / fcl::Sphered collision objects. Clearance
// uses fcl::distance (and fcl::collide's penetration depth when they overlap); overlap uses
// fcl::collide; rays are exact slab tests against the same boxes (FCL has no ray query).
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

#include "collision/collision_world.hpp"

namespace fb {
namespace {

constexpr double kHeight = 1.0;

fcl::Transform3d planarTransform(const Vec2& p, double yaw) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// The query disc as a collision object, one per thread and reused: building a sphere and an
/// object per query (an allocation, a rotation and an AABB each time) cost the planner's
/// validity checks about half their time. The object's transform is the disc's translation, as
/// planarTransform(center, 0) gives it (the identity rotation), so every distance is the same.
fcl::CollisionObjectd& queryDisc(const Disc& disc) {
  struct Query {
    std::shared_ptr<fcl::Sphered> sphere = std::make_shared<fcl::Sphered>(1.0);
    fcl::CollisionObjectd object{sphere};
  };
  thread_local Query q;
  if (q.sphere->radius != disc.radius_m) {
    q.sphere->radius = disc.radius_m;
    q.sphere->computeLocalAABB();
  }
  q.object.setTranslation(fcl::Vector3d(disc.center.x(), disc.center.y(), 0.0));
  q.object.computeAABB();
  return q.object;
}

class FclWorld final : public CollisionWorld {
 public:
  explicit FclWorld(std::vector<Box> boxes) : CollisionWorld(std::move(boxes)) {
    for (const Box& b : boxes_) {
      auto shape = std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), kHeight);
      objects_.push_back(std::make_unique<fcl::CollisionObjectd>(
          shape, planarTransform(b.center, b.yaw_rad)));
      aabbs_.push_back(boxAabb(b));
      frames_.push_back(boxFrame(b));
    }
  }

  std::string_view backend() const override { return "fcl"; }

  double rayCast(const Vec2& origin, const Vec2& dir, double max_range) const override {
    double best = max_range;
    for (size_t i = 0; i < frames_.size(); ++i) {
      // A box whose bounding box is no nearer than the best hit cannot be hit nearer.
      if (pointAabbDistance(origin, aabbs_[i].first, aabbs_[i].second) >= best) continue;
      if (auto t = rayBoxDistance(frames_[i], origin, dir, best)) best = std::min(best, *t);
    }
    return best;
  }

  double clearance(const Disc& disc, double cap) const override {
    fcl::CollisionObjectd& query = queryDisc(disc);
    double best = cap;
    for (size_t i = 0; i < objects_.size(); ++i) {
      const double bound = pointAabbDistance(disc.center, aabbs_[i].first, aabbs_[i].second);
      if (bound - disc.radius_m >= best) continue;
      fcl::DistanceRequestd req;
      fcl::DistanceResultd res;
      fcl::distance(&query, objects_[i].get(), req, res);
      double d = res.min_distance;
      if (d <= 0.0) {
        fcl::CollisionRequestd creq(1, true);
        fcl::CollisionResultd cres;
        fcl::collide(&query, objects_[i].get(), creq, cres);
        d = cres.numContacts() > 0 ? -cres.getContact(0).penetration_depth : 0.0;
      }
      best = std::min(best, d);
    }
    return best;
  }

  bool overlaps(const Disc& disc) const override {
    fcl::CollisionObjectd& query = queryDisc(disc);
    for (size_t i = 0; i < objects_.size(); ++i) {
      if (pointAabbDistance(disc.center, aabbs_[i].first, aabbs_[i].second) > disc.radius_m)
        continue;
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      if (fcl::collide(&query, objects_[i].get(), req, res) > 0) return true;
    }
    return false;
  }

 private:
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  std::vector<std::pair<Vec2, Vec2>> aabbs_;
  std::vector<BoxFrame> frames_;  ///< the boxes with their yaw's sine and cosine, for rays
};

}  // namespace

std::unique_ptr<CollisionWorld> makeFclWorld(std::vector<Box> boxes) {
  return std::make_unique<FclWorld>(std::move(boxes));
}

}  // namespace fb
