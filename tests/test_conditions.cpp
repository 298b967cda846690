#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "shield/follower_shield.hpp"
#include "world/conditions.hpp"
#include "world/controller.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"
#include "world/prediction.hpp"

namespace fb {
namespace {

ConditionSet realistic() { return loadConditions("realistic", "data"); }

EnvSettings withConditions(const ConditionSet& c) {
  EnvSettings s;
  s.conditions = c;
  return s;
}

/// A 12 x 10 m room without obstacles.
Map openRoom() {
  Map m;
  m.name = "open";
  m.bounds_min = {0, 0};
  m.bounds_max = {12, 10};
  m.obstacles = {{{11.5, 9.5}, {0.2, 0.2}, 0.0}};
  m.goal = {{11.0, 9.0}, 0.3};
  return m;
}

/// Drives `env` with a fixed gentle arc for `n` decisions (or until it ends).
void drive(FormationEnv& env, int n) {
  for (int d = 0; d < n && env.outcome() == Outcome::kRunning; ++d) env.step({0.3, 0.2 * std::sin(0.3 * d)});
}

TEST(Conditions, ShippedSetsLoadAndNominalDrawsNothing) {
  const ConditionSet nominal = loadConditions("nominal", "data");
  EXPECT_EQ(nominal.name, "nominal");
  EXPECT_FALSE(nominal.active());
  const ConditionSet r = realistic(), h = loadConditions("harsh", "data");
  EXPECT_TRUE(r.active() && r.noisy() && h.active());
  EXPECT_EQ(r.delay_min, 2);
  EXPECT_EQ(r.delay_max, 6);
  EXPECT_NEAR(r.follower_heading_noise_rad, 3 * M_PI / 180, 1e-12);
  EXPECT_GT(h.lidar_noise_m, r.lidar_noise_m);  // harsh is never nearer nominal than realistic
  EXPECT_GT(h.actuation_noise, r.actuation_noise);
}

TEST(Conditions, NominalWorldIsTheUnconditionedWorldExactly) {
  const Map map = generalizationMap(7);
  FormationEnv plain, nominal(withConditions(loadConditions("nominal", "data")));
  plain.reset(map, 11);
  nominal.reset(map, 11);
  drive(plain, 60);
  drive(nominal, 60);
  EXPECT_EQ(plain.saveState(), nominal.saveState());
  EXPECT_EQ(plain.view().lidar_m, plain.lidar());  // sensed as it is
}

TEST(Conditions, DrawsFollowTheEpisodeSeedAndStayInRange) {
  const ConditionSet c = realistic();
  const FollowerSettings f;
  std::set<int> delays;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const EpisodeConditions e = drawConditions(c, f, seed);
    const EpisodeConditions again = drawConditions(c, f, seed);
    EXPECT_EQ(e.follower.kv_p, again.follower.kv_p);
    EXPECT_EQ(e.noise_seed, again.noise_seed);
    EXPECT_GE(e.follower.delay_decisions, 2);
    EXPECT_LE(e.follower.delay_decisions, 6);
    delays.insert(e.follower.delay_decisions);
    for (auto [x, nom] : {std::pair{e.follower.kv_p, f.kv_p}, {e.follower.kw_p, f.kw_p}, {e.follower.kv_d, f.kv_d}}) {
      EXPECT_GE(x, nom * 0.8 - 1e-12);
      EXPECT_LE(x, nom * 1.2 + 1e-12);
    }
    EXPECT_GE(e.follower.v_max_mps, f.v_max_mps * 0.9 - 1e-12);
    EXPECT_LE(e.follower.v_max_mps, f.v_max_mps * 1.1 + 1e-12);
  }
  EXPECT_EQ(delays.size(), 5u);  // every delay of the range is drawn
  // The starts are nominal's: conditions change the follower and the noise, not where robots start.
  FormationEnv a, b(withConditions(c));
  const Map map = generalizationMap(3);
  a.reset(map, 5);
  b.reset(map, 5);
  EXPECT_EQ(a.leader().x, b.leader().x);
  EXPECT_EQ(a.follower().y, b.follower().y);
}

TEST(Conditions, TheLeaderSensesNoisilyAndTheWorldStaysTrue) {
  FormationEnv env(withConditions(realistic()));
  const Map map = generalizationMap(9);
  env.reset(map, 21);
  drive(env, 5);
  const LeaderView v = env.view();
  EXPECT_NE(v.lidar_m, env.lidar());
  const double dx = v.follower.x - env.follower().x, dy = v.follower.y - env.follower().y;
  EXPECT_GT(std::hypot(dx, dy), 0.0);
  EXPECT_LT(std::hypot(dx, dy), 0.5);  // ten standard deviations
  for (double r : v.lidar_m) EXPECT_TRUE(r >= 0 && r <= env.settings().lidar_range_m);
  // The same episode draws the same noise: a second world gives the same view.
  FormationEnv twin(withConditions(realistic()));
  twin.reset(map, 21);
  drive(twin, 5);
  EXPECT_EQ(twin.view().lidar_m, v.lidar_m);
  EXPECT_EQ(twin.view().follower.x, v.follower.x);
}

TEST(Conditions, SavedStateContinuesExactlyUnderNoise) {
  FormationEnv env(withConditions(loadConditions("harsh", "data")));
  const Map map = generalizationMap(4);
  env.reset(map, 8);
  drive(env, 7);
  FormationEnv copy(withConditions(loadConditions("harsh", "data")));
  copy.restoreState(map, env.saveState());
  EXPECT_EQ(copy.conditions().follower.kv_p, env.conditions().follower.kv_p);
  drive(env, 20);
  drive(copy, 20);
  EXPECT_EQ(env.saveState(), copy.saveState());
  EXPECT_EQ(env.view().follower.x, copy.view().follower.x);
}

TEST(Conditions, TheDelaySweepFixesTheTrueDelayOverTheDraw) {
  FormationEnv env(withConditions(realistic()));
  env.setFollowerDelay(8);
  env.reset(generalizationMap(2), 3);
  EXPECT_EQ(env.conditions().follower.delay_decisions, 8);
  EXPECT_EQ(env.settings().follower.delay_decisions, 4);  // the nominal, what leaders assume
}

TEST(Conditions, MalformedUnknownAndOutOfRangeFilesAreRefusedWithOneLine) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"follower: [1, 2", "not valid YAML"},
      {"follower:\n  delays: [2, 6]", "unknown key follower.delays"},
      {"sensor:\n  lidar_noise_m: 0.1", "unknown key sensor"},
      {"follower:\n  delay: [6, 2]", "follower.delay"},
      {"follower:\n  delay: [2.5, 6]", "follower.delay"},
      {"follower:\n  gain_spread: 1.5", "spreads must be in [0, 0.9]"},
      {"sensing:\n  lidar_dropout: 0.9", "lidar_dropout"},
      {"sensing:\n  lidar_noise_m: -1", "noise figures"},
      {"actuation:\n  noise: nan", "finite number"},
      {"- 1\n- 2", "a condition set is a mapping"},
  };
  for (const auto& [text, what] : bad) {
    try {
      parseConditions(text, "c.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_EQ(msg.rfind("c.yaml", 0), 0u) << msg;
    }
  }
  EXPECT_THROW(loadConditions("no-such-set", "data"), std::invalid_argument);
  EXPECT_EQ(parseConditions("sensing:\n  lidar_noise_m: 0.01\n", "mine.yaml", "mine").name, "mine");
}

TEST(Prediction, TheNominalModelNeverHoldsTheDrawnFollower) {
  ConditionSet c;
  c.name = "slow";
  c.delay_min = c.delay_max = 8;
  c.gain_spread = 0.5;
  FormationEnv env(withConditions(c));
  env.reset(generalizationMap(6), 12);
  ASSERT_EQ(env.conditions().follower.delay_decisions, 8);
  const NominalModel model(env.settings());
  EXPECT_FALSE(model.settings().conditions.active());
  const FollowerSettings nominal;
  PredictionWorld world(model, env.view());
  EXPECT_EQ(world.sim().conditions().follower.delay_decisions, nominal.delay_decisions);
  EXPECT_EQ(world.sim().conditions().follower.kv_p, nominal.kv_p);
  EXPECT_EQ(world.sim().conditions().follower.kw_d, nominal.kw_d);
}

TEST(Prediction, RestartsFromTheViewAndMatchesTheNominalWorld) {
  // Under nominal conditions a prediction restarted from the leader's view (its pose, its trail,
  // the perceived follower and that follower's change since the last decision) drives as the
  // world does, to a tenth of a millimetre; with the true delay at 8 against the nominal 4 it does not.
  const Map map = generalizationMap(14);
  for (int true_delay : {4, 8}) {
    FormationEnv env;
    env.setFollowerDelay(true_delay);
    env.reset(map, 31);
    const NominalModel model(EnvSettings{});
    PredictionWorld world(model, env.view());
    for (int d = 0; d < 12; ++d) {
      env.step({0.3, 0.1});
      world.restart(env.view());
    }
    FormationEnv& sim = world.sim();
    sim.restoreState(world.map(), world.from());
    for (int d = 0; d < 10 && env.outcome() == Outcome::kRunning; ++d) {
      env.step({0.3, -0.2});
      sim.step({0.3, -0.2});
    }
    const double gap = std::hypot(env.follower().x - sim.follower().x, env.follower().y - sim.follower().y);
    // The derivative terms' memory is estimated from the last decision's sighting: within 0.1 mm.
    if (true_delay == 4) EXPECT_LT(gap, 1e-4);
    else EXPECT_GT(gap, 0.02) << gap;
  }
}

TEST(Prediction, TheDelayEstimatorFindsTheTrueDelayFromWhatTheLeaderPerceives) {
  // The follower's true delay is 1, 4 or 7 decisions; the estimator sees only the views (under
  // realistic sensing noise) and the nominal model, which says 4.
  ConditionSet noisy = realistic();
  noisy.delay_min = noisy.delay_max = -1, noisy.gain_spread = noisy.limit_spread = 0;
  for (int true_delay : {1, 4, 7}) {
    FormationEnv env(withConditions(noisy));
    env.setFollowerDelay(true_delay);
    env.reset(openRoom(), {2, 5, 0}, {1.1, 5, 0});
    DelayEstimator est(env.settings());
    for (int d = 0; d < 80 && env.outcome() == Outcome::kRunning; ++d) {
      est.observe(env.view());
      env.step({0.25 + 0.15 * std::sin(0.2 * d), 0.6 * std::sin(0.15 * d)});
    }
    ASSERT_EQ(env.outcome(), Outcome::kRunning);
    EXPECT_EQ(est.delay(), true_delay);
  }
}

TEST(Prediction, TheShieldPredictsFromWhatTheLeaderSensesNotFromTheWorld) {
  // A shielded leader that drives at a wall: the shield stops it in time whatever the follower's
  // true delay, and while the views are the same (the first decision, before the follower moves)
  // so are its commands: it reads the view and the nominal model, never the world's follower.
  class Straight : public Controller {
   public:
    void reset(const Map&, const Pose2&, uint64_t) override {}
    ControlOutput command(const LeaderView&) override { return {{0.5, 0.0}, ControlStatus::kOk}; }
  };
  Map map;
  map.name = "wall";
  map.bounds_min = {0, 0};
  map.bounds_max = {10, 4};
  map.obstacles = {{{4.0, 2.0}, {0.4, 4.0}, 0.0}};
  map.goal = {{9.0, 2.0}, 0.3};
  ShieldSettings s;
  s.on = true;
  std::vector<Command> first;
  for (int true_delay : {0, 8}) {
    FormationEnv env;
    env.setFollowerDelay(true_delay);
    env.reset(map, {1.5, 2, 0}, {0.6, 2, 0});
    ShieldedController c(std::make_unique<Straight>(), s);
    startEpisode(c, env, 1);
    bool stopped = false;
    for (int d = 0; d < 60 && env.outcome() == Outcome::kRunning; ++d) {
      const Command cmd = c.command(env.view()).command;
      stopped = stopped || cmd.v < 0.5;
      if (d == 0) first.push_back(cmd);
      env.step(cmd);
    }
    EXPECT_TRUE(stopped);
    EXPECT_NE(env.outcome(), Outcome::kLeaderCollision);
  }
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].v, first[1].v);  // decision 0 of both episodes
  EXPECT_EQ(first[0].w, first[1].w);
}

}  // namespace
}  // namespace fb
