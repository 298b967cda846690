// Formations of several followers (SPEC section 11): chains and wedges in the world.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "world/formation_env.hpp"
#include "world/seeding.hpp"

namespace fb {
namespace {

/// A 30 x 30 m open map; goal far to the right.
Map openMap() {
  Map m;
  m.name = "open";
  m.bounds_min = {0, 0};
  m.bounds_max = {30, 30};
  m.obstacles = {{{29.5, 29.5}, {0.2, 0.2}, 0.0}};
  m.goal = {{28.0, 15.0}, 0.3};
  m.start.x = {5, 6};
  m.start.y = {14, 16};
  return m;
}

Map suiteRoom(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "data/maps/suite/suite-%05d.yaml", k);
  return loadMap(name);
}

EnvSettings formation(int followers, FormationShape shape) {
  EnvSettings s;
  s.formation.followers = followers;
  s.formation.shape = shape;
  return s;
}

TEST(Formation, OneFollowerIsThePairInAChainAndAWedge) {
  FormationEnv pair, chain(formation(1, FormationShape::kChain)), wedge(formation(1, FormationShape::kWedge));
  const Map m = suiteRoom(7);
  pair.reset(m, 11), chain.reset(m, 11), wedge.reset(m, 11);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> v(-0.2, 0.5), w(-1, 1);
  for (int d = 0; d < 40 && pair.outcome() == Outcome::kRunning; ++d) {
    const Command c{v(rng), w(rng)};
    const StepResult a = pair.step(c), b = chain.step(c), e = wedge.step(c);
    EXPECT_EQ(a.reward, b.reward);
    EXPECT_EQ(a.reward, e.reward);
    EXPECT_EQ(pair.saveState(), chain.saveState());
    EXPECT_EQ(pair.saveState(), wedge.saveState());
  }
}

TEST(Formation, AChainFollowsInOrderWithoutCollisionInTheOpen) {
  FormationEnv env(formation(4, FormationShape::kChain));
  env.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
  for (int k = 1; k < 4; ++k) {  // each starts on its target: d_des behind the one ahead
    EXPECT_NEAR(env.follower(k - 1).x - env.follower(k).x, 0.9, 1e-9);
    EXPECT_NEAR(env.follower(k).y, 15.0, 1e-9);
  }
  for (int d = 0; d < 80; ++d) ASSERT_EQ(env.step({0.4, 0.0}).outcome, Outcome::kRunning) << d;
  for (int k = 1; k < 4; ++k) {
    EXPECT_LT(env.follower(k).x, env.follower(k - 1).x - 0.9);  // in order, apart
    EXPECT_LT(env.formationError(k), 0.9);  // a delayed PD follower at 0.4 m/s lags about 0.8 m more
  }
  EXPECT_EQ(env.collision(), std::make_pair(-1, -1));
}

TEST(Formation, AWedgeHoldsItsSlotsInTheOpenAndClosesInAPassage) {
  FormationSettings f;
  f.shape = FormationShape::kWedge;
  f.followers = 4;
  EXPECT_EQ(wedgeSqueeze(f, 2.0, 0.15), 1.0);
  EXPECT_EQ(wedgeSqueeze(f, 0.8, 0.15), 0.0);  // a passage 1.6 m wide: a column
  EXPECT_NEAR(wedgeSqueeze(f, 0.9 + 0.15 + 0.1 - 0.15, 0.15), 0.5, 1e-12);
  EXPECT_NEAR(slotOffset(f, 0.9, 1, 1.0).y(), 0.9, 1e-12);
  EXPECT_NEAR(slotOffset(f, 0.9, 2, 1.0).y(), -0.9, 1e-12);
  EXPECT_NEAR(slotOffset(f, 0.9, 3, 0.0).x(), -3.6, 1e-12);  // closed: a column
  EXPECT_NEAR(slotOffset(f, 0.9, 2, 0.0).y(), 0.0, 1e-12);
  EXPECT_EQ(slotOffset(f, 0.9, 0, 0.3).x(), -0.9);

  FormationEnv env(formation(3, FormationShape::kWedge));
  env.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
  EXPECT_NEAR(env.follower(1).y, 15.9, 1e-9);  // on the slots
  EXPECT_NEAR(env.follower(2).y, 14.1, 1e-9);
  for (int d = 0; d < 60; ++d) ASSERT_EQ(env.step({0.4, 0.0}).outcome, Outcome::kRunning) << d;
  EXPECT_NEAR(env.follower(1).y, 15.9, 0.02);
  EXPECT_NEAR(env.follower(2).y, 14.1, 0.02);

  // A corridor 1.2 m wide along y = 15: the wedge closes to a column behind the first follower.
  Map corridor = openMap();
  corridor.obstacles = {{{15.0, 15.85}, {30.0, 0.5}, 0.0}, {{15.0, 14.15}, {30.0, 0.5}, 0.0}};
  FormationEnv narrow(formation(3, FormationShape::kWedge));
  narrow.reset(corridor, {8, 15, 0}, {7.1, 15, 0});
  for (int d = 0; d < 60; ++d) ASSERT_EQ(narrow.step({0.4, 0.0}).outcome, Outcome::kRunning) << d;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(narrow.follower(k).y, 15.0, 0.02) << k;
  EXPECT_LT(narrow.follower(2).x, narrow.follower(1).x - 0.9);
  EXPECT_LT(narrow.follower(1).x, narrow.follower(0).x - 0.9);
}

TEST(Formation, CollisionsNameTheRobots) {
  FormationEnv env(formation(2, FormationShape::kChain));
  env.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
  StepResult r;
  for (int d = 0; d < 20 && r.outcome == Outcome::kRunning; ++d) r = env.step({-0.5, 0.0});  // backs into them
  EXPECT_EQ(r.outcome, Outcome::kPairCollision);
  EXPECT_EQ(env.collision(), std::make_pair(1, 0));  // the first follower, with the leader

  Map walled = openMap();
  walled.obstacles.push_back({{8.75, 15.0}, {0.3, 2.0}, 0.0});  // a wall just ahead of the leader
  env.reset(walled, {8, 15, 0}, {7.1, 15, 0});
  r = StepResult{};
  for (int d = 0; d < 20 && r.outcome == Outcome::kRunning; ++d) r = env.step({0.5, 0.0});
  EXPECT_EQ(r.outcome, Outcome::kLeaderCollision);
  EXPECT_EQ(env.collision(), std::make_pair(0, -1));
}

TEST(Formation, ASavedStateContinuesExactlyUnderNoise) {
  for (FormationShape shape : {FormationShape::kChain, FormationShape::kWedge}) {
    EnvSettings s = formation(3, shape);
    s.conditions = loadConditions("realistic", "data");
    s.fair_start_s = 0.0;
    FormationEnv a(s), b(s);
    a.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> v(0.1, 0.4), w(-0.3, 0.3);
    for (int d = 0; d < 15; ++d) ASSERT_EQ(a.step({v(rng), w(rng)}).outcome, Outcome::kRunning);
    b.restoreState(openMap(), a.saveState());
    for (int d = 0; d < 20 && a.outcome() == Outcome::kRunning; ++d) {
      const Command c{v(rng), w(rng)};
      EXPECT_EQ(a.step(c).reward, b.step(c).reward);
      EXPECT_EQ(a.saveState(), b.saveState());
    }
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.follower(k).x, b.follower(k).x);
  }
}

TEST(Formation, APredictionRestartedFromTheViewDrivesEveryFollowerAsTheWorldDoes) {
  for (FormationShape shape : {FormationShape::kChain, FormationShape::kWedge}) {
    const EnvSettings s = formation(3, shape);
    FormationEnv world(s), sim(s);
    world.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
    sim.reset(openMap(), {8, 15, 0}, {7.1, 15, 0});
    auto command = [](int d) { return Command{0.4, d < 20 ? 0.0 : 0.4}; };
    int d = 0;
    Pose2 before;
    for (; d < 24; ++d) before = world.view().follower, world.step(command(d));
    sim.restartFrom(world.view(), &before);
    for (int j = 0; j < 10; ++j, ++d) world.step(command(d)), sim.step(command(d));
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((world.follower(k).position() - sim.follower(k).position()).norm(), 0.05) << formationName(shape) << k;
  }
}

TEST(Formation, EverySuiteRoomStartsFourFollowers) {
  for (FormationShape shape : {FormationShape::kChain, FormationShape::kWedge}) {
    FormationEnv env(formation(4, shape));
    for (int k = 1; k <= 300; ++k) {
      const Map m = suiteRoom(k);
      ASSERT_NO_THROW(env.reset(m, episodeSeed(1, k))) << m.name << " " << formationName(shape);
      for (int j = 0; j < 4; ++j) EXPECT_GT(env.followerClearance(j), 0.0) << m.name;
      EXPECT_GE(env.minPairDistance(), env.settings().d_collision_m) << m.name;
    }
  }
}

TEST(Formation, RefusesBadSettings) {
  for (int n : {0, 5, -1}) EXPECT_THROW(FormationEnv(formation(n, FormationShape::kChain)), std::invalid_argument);
  EXPECT_THROW(parseFormation("circle"), std::invalid_argument);
  EnvSettings s = formation(2, FormationShape::kWedge);
  s.formation.wedge_lateral_m = 0.0;
  EXPECT_THROW(FormationEnv{s}, std::invalid_argument);
  s.formation.wedge_lateral_m = 0.9, s.formation.squeeze_margin_m = -1;
  EXPECT_THROW(FormationEnv{s}, std::invalid_argument);
}

}  // namespace
}  // namespace fb
