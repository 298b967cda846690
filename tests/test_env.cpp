#include <gtest/gtest.h>

#include <set>

#include <algorithm>
#include <cmath>

#include "world/formation_env.hpp"
#include "world/map_generator.hpp"
#include "world/descriptors.hpp"
#include "world/suite_generator.hpp"
#include "world/seeding.hpp"

namespace fb {
namespace {

/// A 10 x 10 m open map with a far-away marker box; goal at (6, 2), no gates.
Map openMap() {
  Map m;
  m.name = "open";
  m.bounds_min = {0, 0};
  m.bounds_max = {10, 10};
  m.obstacles = {{{9.5, 9.5}, {0.2, 0.2}, 0.0}};
  m.goal = {{6.0, 2.0}, 0.3};
  m.start.x = {1, 3};
  m.start.y = {1, 3};
  return m;
}

TEST(Env, HandComputedRewardOfOneStraightStep) {
  FormationEnv env;
  env.reset(openMap(), {2, 2, 0}, {1.1, 2, 0});
  const StepResult r = env.step({0.5, 0.0});
  EXPECT_NEAR(env.leader().x, 2.1, 1e-12);
  // The follower sees the initial leader pose (delay 4 decisions): its target is where it is.
  EXPECT_NEAR(env.follower().x, 1.1, 1e-12);
  EXPECT_NEAR(r.terms.progress, 0.5, 1e-9);   // clip(5 * 0.1)
  EXPECT_NEAR(r.terms.orient, 0.1, 1e-12);
  EXPECT_NEAR(r.terms.velocity, 0.1, 1e-12);  // 0.2 * 0.5 * cos 0
  EXPECT_NEAR(r.terms.smooth, 0.0, 1e-12);
  EXPECT_NEAR(r.terms.formation, -0.3 * 0.1, 1e-9);  // d_pair = 1.0
  EXPECT_NEAR(r.terms.align, 0.0, 1e-12);
  EXPECT_NEAR(r.terms.lidar, 0.0, 1e-12);
  EXPECT_NEAR(r.terms.follower_safety, 0.0, 1e-12);
  EXPECT_NEAR(r.terms.pair, 0.0, 1e-12);
  EXPECT_NEAR(r.reward, 0.67, 1e-9);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.outcome, Outcome::kRunning);
  // Observation: waypoint (goal) 3.9 m ahead; previous action recorded.
  EXPECT_NEAR(r.observation[0], 3.9 / 8.0, 1e-6);
  EXPECT_NEAR(r.observation[1], 0.0, 1e-6);
  EXPECT_NEAR(r.observation[3], 1.0 / 2.0, 1e-6);
  EXPECT_NEAR(r.observation[11], 1.0, 1e-6);
  EXPECT_NEAR(r.observation[14], -1.0, 1e-6);  // follower straight behind: cos(alpha) = -1
  for (int i = 15; i < 36; ++i) EXPECT_NEAR(r.observation[i], 1.0, 1e-6);
}

TEST(Env, FormationTermChargesItsWeightPerMetreUpToItsCap) {
  for (auto [w, cap] : {std::pair{0.3, 1.0}, {0.8, 1.0}, {0.8, 0.3}}) {
    EnvSettings s;
    s.reward.formation_weight = w, s.reward.formation_cap_m = cap;
    FormationEnv env(s);
    env.reset(openMap(), {2, 2, 0}, {0.6, 2, 0});  // 0.5 m further back than d_des
    const StepResult r = env.step({0.0, 0.0});
    const double err = std::abs(env.pairDistance() - 0.9);
    ASSERT_GT(err, 0.35);  // beyond the smaller cap, so that cap binds
    EXPECT_NEAR(r.terms.formation, -w * std::min(err, cap), 1e-12) << w << " " << cap;
  }
}

TEST(Env, SmoothAlignAndLidarTerms) {
  Map m = openMap();
  m.obstacles.push_back({{3.5, 2.0}, {1.0, 4.0}, 0.0});  // face at x = 3.0
  FormationEnv env;
  env.reset(m, {2, 2, 0}, {1.1, 2, 0.2});
  const StepResult r = env.step({0.0, 0.5});
  // Turning in place for 0.2 s at 0.5 rad/s: theta_L = 0.1, the follower does not move.
  EXPECT_NEAR(r.terms.smooth, -0.15 * 0.5, 1e-12);
  EXPECT_NEAR(r.terms.align, -0.1 * std::abs(0.1 - 0.2), 1e-9);
  // The nearest LiDAR return: the ray at -0.1 rad relative to the heading is straight along +x.
  double lmin = 1.0;
  for (double d : env.lidar()) lmin = std::min(lmin, d / 3.0);
  // The ray nearest to +x is at -6 degrees relative to the heading 0.1 rad.
  EXPECT_NEAR(lmin, 1.0 / std::cos(0.1 - M_PI / 30) / 3.0, 1e-9);
  EXPECT_NEAR(r.terms.lidar, -0.5 * std::pow(1.0 - lmin, 4.0), 1e-12);
}

TEST(Env, FollowerSensingAddsTheFollowersClearanceAndTheRaysAroundIt) {
  Map m = openMap();
  m.obstacles.push_back({{1.0, 1.15}, {2.0, 0.3}, 0.0});  // top face at y = 1.3, below the follower
  m.obstacles.push_back({{0.5, 2.0}, {0.2, 4.0}, 0.0});   // face at x = 0.6, 0.8 m behind the follower
  EnvSettings paper;
  FormationEnv plain(paper);
  EnvSettings s;
  s.sensing = Sensing::kFollower;
  FormationEnv env(s);
  const Observation o = env.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});
  const Observation p = plain.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});
  ASSERT_EQ(o.size(), 57u);
  ASSERT_EQ(p.size(), 36u);
  for (int i = 0; i < 36; ++i) EXPECT_EQ(o[i], p[i]) << i;  // the paper's features come first, unchanged
  EXPECT_NEAR(o[36], 0.3, 1e-6);                             // follower centre 0.3 m above the block
  // Follower rays from its heading (0) every 30 degrees, 1.5 m: straight ahead free, straight
  // down (270 degrees) 0.3 m to the block, straight back (180 degrees) 0.8 m to the wall.
  EXPECT_NEAR(o[37 + 0], 1.0, 1e-6);
  EXPECT_NEAR(o[37 + 9], 0.3 / 1.5, 1e-6);
  EXPECT_NEAR(o[37 + 6], 0.8 / 1.5, 1e-6);
  EXPECT_NEAR(o[37 + 8], (0.3 / std::cos(M_PI / 6)) / 1.5, 1e-6);  // 240 degrees: 30 off the normal
  // Leader rear rays at 75, 105, ..., 285 degrees, 3 m: the one at 255 degrees meets the block's
  // top face 0.3 m below the leader's y (1.3 against 1.6) at 0.3 / sin(75) m.
  EXPECT_NEAR(o[49 + 6], 0.3 / std::sin(75 * M_PI / 180) / 3.0, 1e-6);
  EXPECT_NEAR(o[49 + 0], 1.0, 1e-6);  // 75 degrees: up and a little ahead, free
}

TEST(Env, FollowerSafetyAndPairPenalties) {
  Map m = openMap();
  m.obstacles.push_back({{1.0, 1.15}, {2.0, 0.3}, 0.0});  // top face at y = 1.3
  EnvSettings s;
  FormationEnv env(s);
  env.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});  // follower centre 0.3 m above the block, pair 0.6
  const StepResult r = env.step({0.0, 0.0});
  EXPECT_NEAR(env.followerObstacleDistance(), 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(r.terms.follower_safety, -0.5);
  EXPECT_DOUBLE_EQ(r.terms.pair, -0.3);
  s.reward.follower_safety = false;
  FormationEnv ablated(s);
  ablated.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});
  EXPECT_DOUBLE_EQ(ablated.step({0.0, 0.0}).terms.follower_safety, 0.0);
  s.reward.follower_safety = true, s.reward.follower_buffer_m = 0.29, s.reward.follower_safety_penalty = 2.0;
  FormationEnv narrow(s);  // a buffer inside the follower's 0.3 m: no charge
  narrow.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});
  EXPECT_DOUBLE_EQ(narrow.step({0.0, 0.0}).terms.follower_safety, 0.0);
  s.reward.follower_buffer_m = 0.31;
  FormationEnv wide(s);
  wide.reset(m, {2.0, 1.6, 0}, {1.4, 1.6, 0});
  EXPECT_DOUBLE_EQ(wide.step({0.0, 0.0}).terms.follower_safety, -2.0);
}

TEST(Env, LeaderSafetyIsOffByDefaultAndChargesInsideItsBuffer) {
  Map m = openMap();
  m.obstacles.push_back({{2.0, 1.15}, {1.0, 0.3}, 0.0});  // top face at y = 1.3: the leader's rim 0.15 m above
  EnvSettings s;
  FormationEnv paper(s);
  paper.reset(m, {2.0, 1.6, 0}, {1.0, 1.6, 0});
  const StepResult r = paper.step({0.0, 0.0});
  EXPECT_NEAR(paper.leaderClearance(), 0.15, 1e-9);
  EXPECT_DOUBLE_EQ(r.terms.leader_safety, 0.0);
  s.reward.leader_safety_penalty = 0.7, s.reward.leader_buffer_m = 0.2;
  FormationEnv inside(s);
  inside.reset(m, {2.0, 1.6, 0}, {1.0, 1.6, 0});
  const StepResult ri = inside.step({0.0, 0.0});
  EXPECT_DOUBLE_EQ(ri.terms.leader_safety, -0.7);
  EXPECT_NEAR(ri.reward - r.reward, -0.7, 1e-12);
  s.reward.leader_buffer_m = 0.1;
  FormationEnv outside(s);
  outside.reset(m, {2.0, 1.6, 0}, {1.0, 1.6, 0});
  EXPECT_DOUBLE_EQ(outside.step({0.0, 0.0}).terms.leader_safety, 0.0);
}

TEST(Env, LeaderCollisionTerminates) {
  Map m = openMap();
  m.obstacles.push_back({{2.5, 2.0}, {0.2, 2.0}, 0.0});  // face at x = 2.4
  FormationEnv env;
  env.reset(m, {2.2, 2.0, 0}, {1.3, 2.0, 0});
  StepResult r;
  int n = 0;
  do r = env.step({0.5, 0.0}); while (r.outcome == Outcome::kRunning && ++n < 10);
  EXPECT_EQ(r.outcome, Outcome::kLeaderCollision);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_DOUBLE_EQ(r.terms.terminal, -10.0);
  EXPECT_EQ(env.decision(), 1);  // 0.05 m of gap: hit within the first decision
  EXPECT_THROW(env.step({0, 0}), std::logic_error);
}

TEST(Env, PairCollisionAndFollowerCollision) {
  FormationEnv env;
  env.reset(openMap(), {2.0, 2.0, 0}, {1.45, 2.0, 0});  // 0.55 apart: penalised, not collided
  const StepResult r = env.step({-0.5, 0.0});            // reversing into the follower
  EXPECT_EQ(r.outcome, Outcome::kPairCollision);
  EXPECT_TRUE(r.terminated);

  Map m = openMap();
  m.obstacles.push_back({{1.0, 2.0}, {0.2, 2.0}, 0.0});  // right face at x = 1.1
  FormationEnv env2;
  env2.reset(m, {2.2, 2.0, 0}, {1.3, 2.0, M_PI});  // follower faces the wall, 0.05 m of clearance
  env2.setFollowerDelay(0);
  env2.reset(m, {2.2, 2.0, 0}, {1.3, 2.0, M_PI});
  StepResult f;
  int n = 0;
  do f = env2.step({-0.5, 0.0}); while (f.outcome == Outcome::kRunning && ++n < 20);
  EXPECT_EQ(f.outcome, Outcome::kFollowerCollision);
}

TEST(Env, LeaderOnlyModeIgnoresFollowerAndPairCollisions) {
  EnvSettings s;
  s.follower_collisions = false;
  FormationEnv env(s);
  env.reset(openMap(), {2.0, 2.0, 0}, {1.45, 2.0, 0});
  const StepResult r = env.step({-0.5, 0.0});  // would be a pair collision
  EXPECT_EQ(r.outcome, Outcome::kRunning);
  EXPECT_LT(env.pairDistance(), 0.5);
}

TEST(Env, SuccessAndTimeout) {
  FormationEnv env;
  env.reset(openMap(), {5.6, 2.0, 0}, {4.7, 2.0, 0});  // 0.4 m from the goal
  const StepResult r = env.step({0.5, 0.0});           // 0.1 m closer: within 0.3
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_TRUE(r.terminated);
  EXPECT_DOUBLE_EQ(r.terms.terminal, 50.0);

  EnvSettings s;
  s.max_decisions = 3;
  FormationEnv short_env(s);
  short_env.reset(openMap(), {2, 2, 0}, {1.1, 2, 0});
  StepResult t;
  for (int i = 0; i < 3; ++i) t = short_env.step({0.0, 0.0});
  EXPECT_EQ(t.outcome, Outcome::kTimeout);
  EXPECT_TRUE(t.truncated);
  EXPECT_FALSE(t.terminated);
  EXPECT_DOUBLE_EQ(t.terms.terminal, -5.0);
}

TEST(Env, GatesInOrderDriveWaypointIndicatorsAndBonus) {
  Map m = openMap();
  m.gates = {{"first", {2.05, 1.0}, {2.05, 3.0}, 10.0}, {"second", {2.5, 1.0}, {2.5, 3.0}, 20.0}};
  FormationEnv env;
  env.reset(m, {2.0, 2.0, 0}, {1.1, 2.0, 0});
  EXPECT_NEAR((env.waypoint() - Vec2(2.05, 2.0)).norm(), 0, 1e-12);
  StepResult r = env.step({0.5, 0.0});  // to x = 2.1: crosses the first gate
  EXPECT_DOUBLE_EQ(r.terms.gate_bonus, 10.0);
  EXPECT_EQ(r.observation[9], 1.0f);
  EXPECT_EQ(r.observation[10], 0.0f);
  EXPECT_NEAR((env.waypoint() - Vec2(2.5, 2.0)).norm(), 0, 1e-12);
  // progress is measured toward the waypoint in force when the decision started: 0.05 closer
  // then 0.05 beyond: net 0 change of distance to (2.05, 2).
  EXPECT_NEAR(r.terms.progress, 0.0, 1e-9);
  for (int i = 0; i < 5; ++i) r = env.step({0.5, 0.0});
  EXPECT_EQ(env.nextGate(), 2);
  EXPECT_EQ(r.observation[10], 1.0f);
  EXPECT_NEAR((env.waypoint() - Vec2(6.0, 2.0)).norm(), 0, 1e-12);
}

TEST(Env, CrossingTheSecondGateFirstCountsForNothing) {
  Map m = openMap();
  // The second gate lies before the first along the leader's way.
  m.gates = {{"first", {3.0, 1.0}, {3.0, 3.0}, 10.0}, {"second", {2.05, 1.0}, {2.05, 3.0}, 20.0}};
  FormationEnv env;
  env.reset(m, {2.0, 2.0, 0}, {1.1, 2.0, 0});
  StepResult r = env.step({0.5, 0.0});  // crosses "second" while "first" is due
  EXPECT_DOUBLE_EQ(r.terms.gate_bonus, 0.0);
  EXPECT_EQ(env.nextGate(), 0);
  EXPECT_EQ(r.observation[9], 0.0f);
  for (int i = 0; i < 10 && env.nextGate() == 0; ++i) r = env.step({0.5, 0.0});
  EXPECT_EQ(env.nextGate(), 1);  // "first", at x = 3
  EXPECT_DOUBLE_EQ(r.terms.gate_bonus, 10.0);
}

TEST(Env, TheGoalCountsOnlyAfterEveryGate) {
  Map m = openMap();
  m.goal = {{2.3, 2.0}, 0.3};  // reached at once, but the gate lies elsewhere
  m.gates = {{"elsewhere", {5.0, 5.0}, {5.0, 6.0}, 10.0}};
  FormationEnv env;
  env.reset(m, {2.0, 2.0, 0}, {1.1, 2.0, 0});
  const StepResult r = env.step({0.5, 0.0});
  EXPECT_EQ(r.outcome, Outcome::kRunning);
  EXPECT_DOUBLE_EQ(r.terms.terminal, 0.0);
  m.gates.clear();
  env.reset(m, {2.0, 2.0, 0}, {1.1, 2.0, 0});
  EXPECT_EQ(env.step({0.5, 0.0}).outcome, Outcome::kSuccess);
}

TEST(Env, NoGateBonusInADecisionThatEndsInACollision) {
  Map m = openMap();
  m.obstacles.push_back({{2.29, 2.0}, {0.1, 2.0}, 0.0});  // face at x = 2.24, just beyond the gate
  m.gates = {{"gate", {2.05, 1.0}, {2.05, 3.0}, 10.0}};
  FormationEnv env;
  env.reset(m, {2.0, 2.0, 0}, {1.1, 2.0, 0});
  // One decision, x 2.0 -> 2.1: the gate is crossed in its second physics step, the disc
  // touches the wall in its fourth.
  const StepResult r = env.step({0.5, 0.0});
  ASSERT_EQ(r.outcome, Outcome::kLeaderCollision);
  EXPECT_EQ(env.nextGate(), 1);
  EXPECT_DOUBLE_EQ(r.terms.gate_bonus, 0.0);
  EXPECT_DOUBLE_EQ(r.terms.terminal, -10.0);
}

TEST(Env, FollowerSafetySeesTheEdgeOfTheBounds) {
  // No obstacle near the follower, but the edge of the bounds (which ends an episode as a wall
  // does) is 0.3 m away: inside the 0.40 m buffer.
  Map m = openMap();
  FormationEnv env;
  env.reset(m, {2.0, 0.3, 0}, {1.1, 0.3, 0});
  EXPECT_NEAR(env.followerObstacleDistance(), 0.3, 1e-9);
  const StepResult r = env.step({0.0, 0.0});
  EXPECT_DOUBLE_EQ(r.terms.follower_safety, -0.5);
}

TEST(Env, DelayedFollowerSeesThePoseOfTauDecisionsAgo) {
  EnvSettings s;
  s.follower.delay_decisions = 2;
  FormationEnv env(s);
  const Pose2 L0{2, 2, 0.3}, F0{1.2, 1.8, 0.1};
  env.reset(openMap(), L0, F0);
  // Reference: the same loop written out, with an explicit history of leader poses.
  std::vector<Pose2> history{L0};
  Pose2 L = L0, F = F0;
  PdFollower pd(s.follower);
  for (int d = 0; d < 6; ++d) {
    const Command cmd{0.3, 0.4 * std::sin(d)};
    env.step(cmd);
    for (int k = 0; k < 4; ++k) {
      const int now = static_cast<int>(history.size()) - 1;
      const Pose2 seen = history[std::max(0, now - 2 * 4)];
      const Command fc = pd.command(F, seen, 0.05);
      L = integrateUnicycle(L, cmd.v, cmd.w, 0.05);
      F = integrateUnicycle(F, fc.v, fc.w, 0.05);
      history.push_back(L);
    }
  }
  EXPECT_NEAR(env.leader().x, L.x, 1e-12);
  EXPECT_NEAR(env.follower().x, F.x, 1e-12);
  EXPECT_NEAR(env.follower().y, F.y, 1e-12);
  EXPECT_NEAR(env.follower().theta, F.theta, 1e-12);
}

TEST(Env, SeededStartsAreReproducibleAndFollowTheSpec) {
  const Map hard = buildRoom(fixedRoom("hard"));
  FormationEnv a, b;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    a.reset(hard, seed);
    b.reset(hard, seed);
    ASSERT_EQ(a.leader().x, b.leader().x);
    ASSERT_EQ(a.follower().theta, b.follower().theta);
    const Pose2 L = a.leader(), F = a.follower();
    ASSERT_GE(L.x, 1.0); ASSERT_LE(L.x, 7.0);
    ASSERT_GE(L.y, 1.0); ASSERT_LE(L.y, 2.0);
    ASSERT_GE(L.theta, M_PI / 4 - 1e-12); ASSERT_LE(L.theta, 3 * M_PI / 4 + 1e-12);
    const double d = a.pairDistance();
    ASSERT_GE(d, 0.65 - 1e-12); ASSERT_LE(d, 0.8 + 1e-12);
    const Vec2 rel = F.position() - L.position();
    ASSERT_LE(rel.x() * std::cos(L.theta) + rel.y() * std::sin(L.theta), 1e-9);  // behind
    ASSERT_LE(std::abs(wrapAngle(F.theta - L.theta)), 0.5 + 1e-12);
  }
  a.reset(hard, 1);
  const double x1 = a.leader().x;
  a.reset(hard, 2);
  EXPECT_NE(x1, a.leader().x);
}

TEST(Env, BackendsGiveTheSameEpisode) {
  const Map hard = buildRoom(fixedRoom("hard"));
  EnvSettings sb, sf;
  sf.collision_backend = "fcl";
  FormationEnv b(sb), f(sf);
  b.reset(hard, 9);
  f.reset(hard, 9);
  for (int i = 0; i < 60; ++i) {
    const Command c{0.4, 0.6 * std::sin(0.2 * i)};
    const StepResult rb = b.step(c), rf = f.step(c);
    ASSERT_NEAR(rb.reward, rf.reward, 1e-6);
    ASSERT_EQ(rb.outcome, rf.outcome);
    if (rb.outcome != Outcome::kRunning) break;
  }
}

TEST(EnvSettings, ValidationNamesTheSetting) {
  EnvSettings s;
  s.physics_dt_s = -1;
  try {
    validate(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physics_dt_s"), std::string::npos);
  }
  EnvSettings t;
  t.collision_backend = "ode";
  EXPECT_THROW(FormationEnv{t}, std::invalid_argument);
  EnvSettings u;
  u.reward.goal_reward = std::nan("");
  EXPECT_THROW(validate(u), std::invalid_argument);
  FormationEnv env;
  env.reset(openMap(), {2, 2, 0}, {1.1, 2, 0});
  EXPECT_THROW(env.step({std::nan(""), 0.0}), std::invalid_argument);
}

TEST(Env, CommandsAreSaturatedByTheWorld) {
  FormationEnv env;
  env.reset(openMap(), {2, 2, 0}, {1.1, 2, 0});
  env.step({3.0, 0.0});
  EXPECT_NEAR(env.leader().x, 2.1, 1e-12);  // 0.5 m/s for 0.2 s
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

TEST(Seeding, Mix63IsABijectionWithItsInverse) {
  std::mt19937_64 r(3);
  for (int i = 0; i < 100000; ++i) {
    const uint64_t x = r() >> 1;
    ASSERT_EQ(mix63(x) >> 63, 0u);
    ASSERT_EQ(unmix63(mix63(x)), x);
  }
}

/// The old training starts were splitmix64(seed * 0x10001 + index): seed s, episode 65,537 + k
/// met seed s + 1, episode k. In tagged streams no two (stream, seed, index) triples meet.
TEST(Seeding, TaggedStreamsNeverMeet) {
  for (uint64_t s : {0ull, 1ull, 7ull, 268435454ull})
    for (uint64_t k : {0ull, 1ull, 99ull}) {
      EXPECT_NE(streamSeed(Stream::kTrainingStart, s, 65537 + k), streamSeed(Stream::kTrainingStart, s + 1, k));
      EXPECT_NE(streamSeed(Stream::kValidationMap, 0, k), streamSeed(Stream::kValidationStart, 0, k));
    }
  std::set<uint64_t> seen;
  for (auto st : {Stream::kTrainingStart, Stream::kTrainingRng, Stream::kValidationHard, Stream::kValidationMap,
                  Stream::kValidationStart})
    for (uint64_t s = 0; s < 4; ++s)
      for (uint64_t i = 0; i < 3000; ++i) {
        const uint64_t v = streamSeed(st, s, i);
        ASSERT_EQ(v >> 63, 1u);
        ASSERT_TRUE(seen.insert(v).second);
      }
  // the validation sets are their own streams: 100,000 episodes of one do not reach the next
  EXPECT_NE(streamSeed(Stream::kValidationHard, 0, 100000), streamSeed(Stream::kValidationMap, 0, 0));
  EXPECT_THROW(streamSeed(Stream::kTrainingStart, kMaxStreamSeed + 1, 0), std::out_of_range);
  EXPECT_THROW(streamSeed(Stream::kTrainingStart, 0, kMaxStreamIndex + 1), std::out_of_range);
}

/// A damaged environment state is refused before any of it is cast.
TEST(Env, RestoreStateRefusesNumbersOutOfRange) {
  FormationEnv env;
  const Map map = buildRoom(fixedRoom("hard"));
  env.reset(map, 4);
  const std::vector<double> good = env.saveState();
  FormationEnv other;
  other.restoreState(map, good);
  EXPECT_EQ(other.saveState(), good);
  for (size_t i : {8, 9, 10, 15}) {
    for (double bad : {-1.0, 0.5, 1e12, std::nan("")}) {
      std::vector<double> v = good;
      v[i] = bad;
      EXPECT_THROW(other.restoreState(map, v), std::invalid_argument) << "field " << i << " = " << bad;
    }
  }
}

TEST(Seeding, EvaluationAndValidationStreamsAreDisjointByTheirTopBit) {
  for (uint64_t run : {0ull, 1ull, 7ull, 123456789ull})
    for (int i = 0; i < 2000; ++i) {
      ASSERT_EQ(episodeSeed(run, i) >> 63, 0u);
      ASSERT_EQ(episodeMapSeed(episodeSeed(run, i), 0x6E6Full) >> 63, 0u);
    }
  for (int i = 0; i < 300000; i += 7) ASSERT_EQ(validationSeed(i) >> 63, 1u);
  EXPECT_NE(episodeSeed(1, 0), episodeSeed(1, 1));
  EXPECT_NE(episodeSeed(1, 0), episodeSeed(2, 0));
  EXPECT_EQ(episodeSeed(1, 5), episodeSeed(1, 5));
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

/// Pure pursuit of the observation's waypoint: what a leader that trusts its guidance does.
Command pursue(const FormationEnv& env) {
  const Vec2 d = env.waypoint() - env.leader().position();
  const double err = wrapAngle(std::atan2(d.y(), d.x()) - env.leader().theta);
  return {std::abs(err) > 1.2 ? 0.0 : 0.4, std::clamp(2.0 * err, -1.0, 1.0)};
}

/// Path guidance with a short look-ahead, so that pure pursuit does not cut corners into boxes.
EnvSettings pathGuided() {
  EnvSettings s;
  s.guidance.mode = Guidance::kPath;
  s.guidance.lookahead_m = 0.6;
  return s;
}

TEST(PathGuidance, WaypointLiesAheadOnTheReferencePath) {
  const Map map = suiteMap(17);
  FormationEnv env(pathGuided()), gate;
  env.reset(map, 5);
  gate.reset(map, 5);
  ASSERT_TRUE(env.pathGuide().active());
  EXPECT_LT(env.pathProgress(), 3.0);
  const Vec2 w = env.waypoint();
  EXPECT_LT((w - env.pathGuide().at(env.pathProgress() + 0.6)).norm(), 1e-12);
  EXPECT_LT((env.pathGuide().points().front() - env.leader().position()).norm(), 0.15);  // from the start
  EXPECT_LT((env.pathGuide().at(env.pathGuide().project(w, 0, 1e9)) - w).norm(), 1e-9);  // on the path
  EXPECT_GT((w - gate.waypoint()).norm(), 0.1);  // not the gate's midpoint
  // The goal-distance feature is the path left to drive.
  EXPECT_NEAR(env.view().features[2] * 8.0, env.pathGuide().length() - env.pathProgress(), 1e-5);
  EXPECT_GE(env.pathGuide().length(), (map.goal.position - env.leader().position()).norm() - 1.0);
}

TEST(PathGuidance, ProgressRewardIsTheArcLengthGainedAndNeverJumps) {
  int successes = 0;
  for (uint64_t room : {3, 17, 42, 77}) {
    const Map map = suiteMap(room);
    FormationEnv env(pathGuided());
    env.reset(map, room);
    ASSERT_TRUE(env.pathGuide().active()) << room;
    StepResult r;
    do {
      const double before = env.pathProgress();
      r = env.step(pursue(env));
      const double gained = env.pathProgress() - before;
      EXPECT_LE(std::abs(gained), 0.5 + 1e-9) << room;  // followed within its window
      EXPECT_NEAR(r.terms.progress, std::clamp(5.0 * gained, -1.0, 1.0), 1e-12) << room;
    } while (!r.terminated && !r.truncated);
    if (r.outcome == Outcome::kSuccess) {
      ++successes;
      EXPECT_GT(env.pathProgress(), env.pathGuide().length() - 1.0) << room;
    }
  }
  EXPECT_GE(successes, 3);  // a pursuer of the guidance gets through most of these rooms
}

TEST(PathGuidance, ChangesWhatTheLeaderSeesNotThePhysics) {
  const Map map = suiteMap(42);
  FormationEnv path(pathGuided()), gate;
  path.reset(map, 9);
  gate.reset(map, 9);
  for (int k = 0; k < 60; ++k) {
    const Command c = pursue(path);
    const StepResult a = path.step(c), b = gate.step(c);
    EXPECT_EQ(path.leader().x, gate.leader().x);
    EXPECT_EQ(path.follower().y, gate.follower().y);
    EXPECT_EQ(a.outcome, b.outcome);
    if (a.terminated || a.truncated) break;
  }
}

TEST(PathGuidance, SavedStateContinuesExactly) {
  const Map map = suiteMap(3);
  FormationEnv a(pathGuided()), b(pathGuided());
  a.reset(map, 3);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(a.step(pursue(a)).outcome, Outcome::kRunning);
  b.restoreState(map, a.saveState());
  EXPECT_EQ(a.pathProgress(), b.pathProgress());
  for (int k = 0; k < 20; ++k) {
    const Command c = pursue(a);
    const StepResult ra = a.step(c), rb = b.step(c);
    EXPECT_EQ(ra.reward, rb.reward);
    EXPECT_EQ(ra.observation, rb.observation);
    if (ra.terminated || ra.truncated) break;
  }
  // A state saved under gate guidance is not one of these settings.
  FormationEnv gate;
  gate.reset(map, 4);
  EXPECT_THROW(b.restoreState(map, gate.saveState()), std::invalid_argument);
}

TEST(PathGuidance, AWiderMarginKeepsThePathFartherFromTheMap) {
  auto clearance = [](const Map& map, const PathGuide& g) {
    const MapDistance d(map);
    double least = 1e9;
    for (double s = 0; s <= g.length(); s += 0.02) least = std::min(least, d.at(g.at(s)));
    return least;
  };
  int wider = 0;
  for (uint64_t room : {3, 17, 42, 77, 5}) {
    const Map map = suiteMap(room);
    PathGuide tight, wide;
    ASSERT_TRUE(tight.build(map));
    ASSERT_TRUE(wide.build(map, 0.25));
    EXPECT_GE(clearance(map, tight), 0.15 + 0.1 - 1e-3) << room;
    const double c = clearance(map, wide);
    if (c >= 0.15 + 0.25 - 1e-3) ++wider;  // else no such path: the 0.1 m one
    EXPECT_GE(c, 0.15 + 0.1 - 1e-3) << room;
  }
  EXPECT_GE(wider, 3);
}

TEST(PathGuidance, AMapWithoutAReferencePathFallsBackToTheGate) {
  Map map = buildRoom(fixedRoom("hard"));
  for (Gate& g : map.gates) {  // wall the door up: no path, but the world still runs
    Box b;
    b.center = g.midpoint();
    b.size = {0.3, 2.5};
    map.obstacles.push_back(b);
  }
  EnvSettings loose = pathGuided();
  loose.fair_start_s = 0.0;
  FormationEnv e2(loose);
  e2.reset(map, 1);
  EXPECT_FALSE(e2.pathGuide().active());
  EXPECT_LT((e2.waypoint() - map.gates[0].midpoint()).norm(), 1e-12);
}

}  // namespace
}  // namespace fb
