#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "collision/collision_world.hpp"

namespace fb {
namespace {

std::vector<Box> sampleBoxes() {
  return {
      {{4.0, -0.05}, {8.2, 0.1}, 0.0},   // bottom wall
      {{-0.05, 4.0}, {0.1, 8.2}, 0.0},   // left wall
      {{1.5, 4.0}, {3.0, 0.1}, 0.0},     // inner wall, left part
      {{3.0, 2.0}, {1.0, 0.5}, 0.6},     // a rotated block
      {{6.0, 6.0}, {0.4, 2.0}, -1.1},
  };
}

class BackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<CollisionWorld> world = makeCollisionWorld(GetParam(), sampleBoxes());
};

TEST_P(BackendTest, RayHitsWallAtHandComputedDistance) {
  // From (1, 1) straight down: the bottom wall's top face is at y = 0.
  EXPECT_NEAR(world->rayCast({1.0, 1.0}, {0.0, -1.0}, 3.0), 1.0, 1e-9);
  // Straight left to the left wall's inner face at x = 0.
  EXPECT_NEAR(world->rayCast({0.7, 3.0}, {-1.0, 0.0}, 3.0), 0.7, 1e-9);
  // Diagonal down-left from (1, 1): hits the bottom wall at (0, 0) corner region, distance sqrt(2).
  const Vec2 d = Vec2{-1.0, -1.0}.normalized();
  EXPECT_NEAR(world->rayCast({1.0, 1.0}, d, 3.0), std::sqrt(2.0), 1e-9);
  // Up from (1.0, 3.0) to the inner wall's lower face at y = 3.95.
  EXPECT_NEAR(world->rayCast({1.0, 3.0}, {0.0, 1.0}, 3.0), 0.95, 1e-9);
}

TEST_P(BackendTest, RayMissReturnsRange) {
  EXPECT_DOUBLE_EQ(world->rayCast({4.0, 5.0}, {0.0, 1.0}, 2.0), 2.0);
}

TEST_P(BackendTest, ClearanceOfDiscIsHandComputed) {
  // Disc of radius 0.15 at (1, 1): nearest is the bottom or left wall face, 1.0 away.
  EXPECT_NEAR(world->clearance({{1.0, 1.0}, 0.15}), 0.85, 1e-9);
  // Penetrating the inner wall by 0.05 from below: centre at y = 3.85, wall face at 3.95.
  EXPECT_NEAR(world->clearance({{1.0, 3.85}, 0.15}), -0.05, 1e-9);
  // Cap: far away from everything reports at most the cap.
  EXPECT_LE(world->clearance({{4.5, 5.0}, 0.15}, 0.4), 0.4 + 1e-12);
}

TEST_P(BackendTest, OverlapMatchesClearanceSign) {
  EXPECT_TRUE(world->overlaps({{1.0, 3.85}, 0.15}));
  EXPECT_FALSE(world->overlaps({{1.0, 3.7}, 0.15}));
  EXPECT_TRUE(world->overlaps({{0.1, 0.1}, 0.15}));
}

TEST_P(BackendTest, ScanFillsEveryRay) {
  std::vector<double> angles{-0.5, 0.0, 0.5}, out(3, -1.0);
  world->scan({1.0, 1.0}, -M_PI / 2, angles, 3.0, out);
  EXPECT_NEAR(out[1], 1.0, 1e-9);
  for (double r : out) EXPECT_GT(r, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Backends, BackendTest, ::testing::Values("bullet", "fcl"));

TEST(CollisionFactory, UnknownBackendIsAnError) {
  try {
    makeCollisionWorld("ode", {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bullet"), std::string::npos);
  }
}

TEST(CollisionAgreement, BackendsAgreeOnRandomRaysAndDiscs) {
  auto bullet = makeCollisionWorld("bullet", sampleBoxes());
  auto fcl = makeCollisionWorld("fcl", sampleBoxes());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.5, 8.5), ua(-M_PI, M_PI), ur(0.05, 0.5);
  int hits = 0, overlaps = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 o{ux(rng), ux(rng)};
    double inside = std::numeric_limits<double>::infinity();
    for (const Box& b : sampleBoxes()) inside = std::min(inside, boxSignedDistance(b, o));
    if (inside <= 0.0) continue;  // rays start outside obstacles (the robot's centre is clear)
    const double a = ua(rng);
    const Vec2 d{std::cos(a), std::sin(a)};
    const double rb = bullet->rayCast(o, d, 3.0), rf = fcl->rayCast(o, d, 3.0);
    ASSERT_NEAR(rb, rf, 1e-6) << "ray " << i << " o=" << o.transpose() << " d=" << d.transpose();
    hits += rf < 3.0;
    const Disc disc{o, ur(rng)};
    const double cb = bullet->clearance(disc), cf = fcl->clearance(disc);
    // Exact reference: min over boxes of the signed distance, minus the radius.
    double exact = std::numeric_limits<double>::infinity();
    for (const Box& b : sampleBoxes()) exact = std::min(exact, boxSignedDistance(b, o));
    exact -= disc.radius_m;
    ASSERT_NEAR(cb, cf, 1e-6) << "disc " << i << " at " << o.transpose();
    ASSERT_NEAR(cf, exact, 1e-6) << "disc " << i;
    ASSERT_EQ(bullet->overlaps(disc), fcl->overlaps(disc)) << "disc " << i;
    overlaps += exact < 0;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(overlaps, 100);
}

TEST(Geometry, SegmentsIntersect) {
  EXPECT_TRUE(segmentsIntersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_FALSE(segmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_TRUE(segmentsIntersect({0.5, -1}, {0.5, 0}, {0, 0}, {1, 0}));  // touching
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
}

// Bullet's clearance runs GJK only on the boxes that could still be the nearest; the minimum is
// the one GJK on every box gives, to the bit (each one-box world runs GJK on its box).
TEST(CollisionAgreement, BulletClearancePrunesWithoutChangingTheResult) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 6.0), us(0.15, 0.6), ua(-M_PI, M_PI), ur(0.05, 0.5);
  std::vector<Box> boxes;
  for (int i = 0; i < 80; ++i) boxes.push_back({{ux(rng), ux(rng)}, {us(rng), us(rng)}, i % 3 ? 0.0 : ua(rng)});
  auto all = makeCollisionWorld("bullet", boxes);
  std::vector<std::unique_ptr<CollisionWorld>> one;
  for (const Box& b : boxes) one.push_back(makeCollisionWorld("bullet", {b}));
  for (int k = 0; k < 2000; ++k) {
    const Disc disc{{ux(rng), ux(rng)}, ur(rng)};
    for (double cap : {1.0, std::numeric_limits<double>::infinity()}) {
      double expected = cap;
      for (const auto& w : one) expected = std::min(expected, w->clearance(disc, cap));
      ASSERT_EQ(all->clearance(disc, cap), expected) << "disc " << k << " cap " << cap;
    }
  }
}

}  // namespace
}  // namespace fb
