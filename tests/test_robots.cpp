#include <gtest/gtest.h>

#include <cmath>

#include "world/robots.hpp"

namespace fb {
namespace {

TEST(Unicycle, StraightAndArc) {
  const Pose2 a = integrateUnicycle({1, 2, 0}, 0.5, 0.0, 2.0);
  EXPECT_NEAR(a.x, 2.0, 1e-12);
  EXPECT_NEAR(a.y, 2.0, 1e-12);
  // Quarter circle of radius 1: v = 1, w = 1, t = pi/2 from (0,0,0) ends at (1, 1, pi/2).
  const Pose2 b = integrateUnicycle({0, 0, 0}, 1.0, 1.0, M_PI / 2);
  EXPECT_NEAR(b.x, 1.0, 1e-12);
  EXPECT_NEAR(b.y, 1.0, 1e-12);
  EXPECT_NEAR(b.theta, M_PI / 2, 1e-12);
}

TEST(Follower, VirtualTargetIsBehindTheLeader) {
  const Vec2 t = virtualTarget({2.0, 1.0, M_PI / 2}, 0.9);
  EXPECT_NEAR(t.x(), 2.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.1, 1e-12);
}

TEST(Follower, ProportionalTermsMatchEq9And10) {
  PdFollower pd;
  // Target (0.3, 0.1) seen from a follower at the origin facing +x.
  const Command c = pd.command({0, 0, 0}, {1.2, 0.1, 0.0}, 0.05);
  EXPECT_NEAR(c.v, 0.8 * 0.3, 1e-12);
  EXPECT_NEAR(c.w, 1.4 * std::atan(0.1 / 0.3), 1e-12);
}

TEST(Follower, DerivativeTermsUseTheLastError) {
  PdFollower pd;
  pd.command({0, 0, 0}, {1.2, 0.1, 0.0}, 1.0);                 // e = (0.3, 0.1)
  const Command c = pd.command({0, 0, 0}, {1.3, 0.1, 0.0}, 1.0);  // e = (0.4, 0.1)
  const double et0 = std::atan(0.1 / 0.3), et1 = std::atan(0.1 / 0.4);
  EXPECT_NEAR(c.v, 0.8 * 0.4 + 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(c.w, 1.4 * et1 + 0.1 * (et1 - et0), 1e-12);
}

TEST(Follower, ErrorIsInTheFollowersFrame) {
  PdFollower pd;
  // Follower faces +y; the target (0, 0.3) is straight ahead: e_x = 0.3, e_y = 0.
  const Command c = pd.command({0, 0, M_PI / 2}, {0.0, 1.2, M_PI / 2}, 0.05);
  EXPECT_NEAR(c.v, 0.24, 1e-12);
  EXPECT_NEAR(c.w, 0.0, 1e-12);
}

TEST(Follower, Saturates) {
  PdFollower pd;
  EXPECT_DOUBLE_EQ(pd.command({0, 0, 0}, {5.0, 0.0, 0.0}, 0.05).v, 0.45);
  pd.reset();
  EXPECT_DOUBLE_EQ(pd.command({0, 0, 0}, {1.0, 3.0, 0.0}, 0.05).w, 1.0);  // 1.4 atan(30) > 1
  PdFollower back;
  const Command r = back.command({0, 0, 0}, {-3.0, 0.0, 0.0}, 0.05);  // target behind: reverse
  EXPECT_DOUBLE_EQ(r.v, -0.45);
}

TEST(DelayLine, ServesThePoseOfDelayStepsAgo) {
  PoseDelayLine line;
  line.reset({0, 0, 0}, 3);
  for (int k = 1; k <= 3; ++k) {
    line.push({double(k), 0, 0});
    EXPECT_DOUBLE_EQ(line.delayed().x, 0.0);  // not enough history yet: the initial pose
  }
  line.push({4, 0, 0});
  EXPECT_DOUBLE_EQ(line.delayed().x, 1.0);
  line.push({5, 0, 0});
  EXPECT_DOUBLE_EQ(line.delayed().x, 2.0);
  PoseDelayLine none;
  none.reset({0, 0, 0}, 0);
  none.push({7, 0, 0});
  EXPECT_DOUBLE_EQ(none.delayed().x, 7.0);
}

}  // namespace
}  // namespace fb
