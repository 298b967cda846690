// Fair starts (SPEC section 1, EnvSettings::fair_start_s): no drawn start lets the follower
// collide while the leader stands still. The oracle is the world itself: the episode is stepped
// with a zero command for 2 s and must still be running.
#include <gtest/gtest.h>

#include <cmath>

#include "world/formation_env.hpp"
#include "world/map_generator.hpp"

namespace fb {
namespace {

constexpr int kStandingDecisions = 10;  // 2 s of 0.2 s decisions

/// Steps a standing leader for 2 s; returns the outcome (kRunning when nothing collided).
Outcome standStill(FormationEnv& env) {
  for (int k = 0; k < kStandingDecisions; ++k) {
    const StepResult r = env.step({0.0, 0.0});
    if (r.outcome != Outcome::kRunning) return r.outcome;
  }
  return Outcome::kRunning;
}

/// How many of `n` seeded starts on the map of `map_for(i)` collide under a standing leader.
template <class MapFor>
int collidingStarts(FormationEnv& env, MapFor map_for, int n, uint64_t salt) {
  int bad = 0;
  for (int i = 0; i < n; ++i) {
    env.reset(map_for(i), salt * 1000003ull + static_cast<uint64_t>(i));
    if (standStill(env) != Outcome::kRunning) ++bad;
  }
  return bad;
}

EnvSettings fastWorld() {
  EnvSettings s;
  s.collision_backend = "fcl";
  return s;
}

class FairStartsOnFixedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(FairStartsOnFixedMap, HundredThousandStartsNoneCollidesUnderAStandingLeader) {
  const Map m = buildRoom(fixedRoom(GetParam()));
  FormationEnv env(fastWorld());
  EXPECT_EQ(collidingStarts(env, [&](int) { return m; }, 100000, 7), 0);
}
INSTANTIATE_TEST_SUITE_P(Fixed, FairStartsOnFixedMap, ::testing::Values("easy", "medium", "hard"));

TEST(FairStarts, TwentyThousandGeneratedRoomsNoneCollides) {
  FormationEnv env(fastWorld());
  EXPECT_EQ(collidingStarts(env, [](int i) { return generalizationMap(static_cast<uint64_t>(i)); }, 10000, 11), 0);
  EXPECT_EQ(collidingStarts(env, [](int i) { return variedMap(static_cast<uint64_t>(i)); }, 10000, 13), 0);
}

TEST(FairStarts, WithoutTheRuleSomeHardStartsDoCollide) {
  // The rule is what removes them: the same draws without it include unfair starts.
  EnvSettings s = fastWorld();
  s.fair_start_s = 0.0;
  FormationEnv env(s);
  const Map hard = buildRoom(fixedRoom("hard"));
  EXPECT_GT(collidingStarts(env, [&](int) { return hard; }, 20000, 7), 0);
}

TEST(FairStarts, MostStartsAreUnchangedByTheRule) {
  // A fair first draw is kept as it is, so only the rejected few episodes move.
  EnvSettings off = fastWorld();
  off.fair_start_s = 0.0;
  FormationEnv with(fastWorld()), without(off);
  const Map hard = buildRoom(fixedRoom("hard"));
  int same = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    with.reset(hard, seed);
    without.reset(hard, seed);
    same += with.leader().x == without.leader().x && with.follower().y == without.follower().y;
  }
  EXPECT_GE(same, 1900);
  EXPECT_LT(same, 2000);
}

TEST(FairStarts, MapWhoseStartRegionAdmitsNoFairStartIsRefused) {
  // Leader 0.8 m above the bottom wall facing up: the follower's target (0.9 m behind) lies
  // beyond the wall, so whatever its start the follower reverses into the wall within 2 s.
  Map m;
  m.name = "against-the-wall";
  m.bounds_min = {0, 0};
  m.bounds_max = {8, 8};
  m.obstacles = {{{4.0, -0.05}, {8.2, 0.1}, 0.0}};
  m.goal = {{4.0, 6.0}, 0.3};
  m.start.x = {2.0, 6.0};
  m.start.y = {0.8, 0.8};
  m.start.yaw = {M_PI / 2, M_PI / 2};
  FormationEnv env(fastWorld());
  try {
    env.reset(m, 1);
    FAIL() << "an unfair start region was accepted";
  } catch (const StartError& e) {
    EXPECT_NE(std::string(e.what()).find("against-the-wall"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fair start"), std::string::npos);
  }
  EnvSettings off = fastWorld();
  off.fair_start_s = 0.0;
  FormationEnv unchecked(off);
  unchecked.reset(m, 1);
  EXPECT_EQ(standStill(unchecked), Outcome::kFollowerCollision);
}

TEST(FairStarts, SettingIsValidated) {
  EnvSettings s;
  s.fair_start_s = std::nan("");
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.fair_start_s = -1;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

}  // namespace
}  // namespace fb
