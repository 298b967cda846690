// Tests of the dqn controller: greedy acting, its shield and stall recovery, and the fast forward
// pass (GreedyNetwork) against LibTorch's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "learning/dqn_agent.hpp"
#include "learning/dqn_controller.hpp"
#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "learning/q_network.hpp"
#include "shield/follower_shield.hpp"
#include "shield/stall_recovery.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"
#include "world/seeding.hpp"
#include "world/suite_generator.hpp"
#include "tests/learning_test_helpers.hpp"

namespace fb {

/// The dqn leader behind the follower shield (the shield off: the network alone), as the shield
/// tests drive it.
class ShieldedDqn : public ShieldedController {
 public:
  explicit ShieldedDqn(const LoadedModel& m, const ShieldSettings& s = {}, double reach_m = 0.0)
      : ShieldedController(std::make_unique<DqnController>(m, reach_m), s, "dqn") {}
};
namespace {

TEST(DqnController, ActsGreedilyWithItsOwnFrameStack) {
  const auto dir = tempDir("model_ctrl");
  const auto path = savedModel(dir);
  DqnController c(path);
  LoadedModel m = loadModel(path);
  LeaderView v;
  v.features.resize(36);
  for (int i = 0; i < 36; ++i) v.features[i] = 0.01f * i;
  c.reset(Map{}, Pose2{}, 0);
  const ControlOutput out = c.command(v);
  torch::Tensor x = torch::empty({1, 108});
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 36; ++i) x[0][k * 36 + i] = v.features[i];
  const int a = greedyActions(m.net, x)[0];
  EXPECT_DOUBLE_EQ(out.command.v, m.info.actions.actions[a].v);
  EXPECT_DOUBLE_EQ(out.command.w, m.info.actions.actions[a].w);
  std::filesystem::remove_all(dir);
}

TEST(DqnController, FrameStackBeyondTheFirstDecision) {
  // Over a real episode the controller's input at decision k must be observations k-2, k-1, k
  // (oldest first): its actions are compared with a stack kept here.
  const auto dir = tempDir("model_stack");
  const auto path = savedModel(dir);
  DqnController c(path);
  LoadedModel m = loadModel(path);
  FormationEnv env;
  const Map hard = buildRoom(fixedRoom("hard"));
  FrameStack fs(3);
  fs.reset(env.reset(hard, 5));
  c.reset(hard, env.leader(), 5);
  torch::Tensor x = torch::empty({1, 108});
  std::set<int> seen;
  for (int k = 0; k < 40; ++k) {
    const ControlOutput out = c.command(env.view());
    std::copy(fs.values().begin(), fs.values().end(), x.data_ptr<float>());
    const int a = greedyActions(m.net, x)[0];
    seen.insert(a);
    ASSERT_DOUBLE_EQ(out.command.v, m.info.actions.actions[a].v) << "decision " << k;
    ASSERT_DOUBLE_EQ(out.command.w, m.info.actions.actions[a].w) << "decision " << k;
    const StepResult r = env.step(out.command);
    if (r.terminated || r.truncated) break;
    fs.push(r.observation);
  }
  std::filesystem::remove_all(dir);
}

/// Decisions the pair lasts in a copy of `env` after `a` held for `hold` decisions, then the
/// greedy actions of `m` (stack `fs`), over `horizon` decisions, without a collision (first) and
/// with both robots' rim clearance at least the margin (second): horizon + 1 when it lasts.
std::pair<int, int> lastsInCopy(const FormationEnv& env, LoadedModel& m, FrameStack fs, int a, const ShieldSettings& s) {
  FormationEnv sim(env.settings());
  sim.restoreState(env.map(), env.saveState());
  GreedyNetwork g(m.net);
  int clear = s.horizon + 1;
  for (int d = 0; d < s.horizon; ++d) {
    const int act = d < s.hold ? a : g.greedy(fs.values().data());
    const StepResult r = sim.step(m.info.actions.actions[act]);
    if (r.outcome == Outcome::kSuccess || r.truncated) return {s.horizon + 1, clear};
    if (r.terminated) return {d, std::min(clear, d)};
    if (clear > s.horizon && std::min(sim.leaderClearance(), sim.followerClearance()) < s.margin_m) clear = d;
    fs.push(r.observation);
  }
  return {s.horizon + 1, clear};
}

TEST(DqnController, ShieldOverridesOnlyActionsPredictedToEndInACollision) {
  // An untrained network drives into walls: wherever the shielded leader does not take the
  // greedy action, that action, driven in a copy of the world, ends in a collision within the
  // horizon (with a margin: or comes closer than the margin) while the one taken lasts at least
  // as long; and the shield does override.
  const auto dir = tempDir("model_shield");
  const auto path = savedModel(dir);
  LoadedModel m = loadModel(path);
  GreedyNetwork g(m.net);
  FormationEnv env;
  const Map hard = buildRoom(fixedRoom("hard"));
  for (double margin : {0.0, 0.1}) {
    SCOPED_TRACE(margin);
    ShieldSettings s;
    s.on = true, s.horizon = 6, s.hold = 2, s.margin_m = margin;
    ShieldedDqn shielded(m, s);
    int overrides = 0, decisions = 0;
    for (uint64_t ep = 0; ep < 4; ++ep) {
      FrameStack fs(3);
      fs.reset(env.reset(hard, ep));
      fb::startEpisode(shielded, env, ep);
      for (;;) {
        const Command c = shielded.command(env.view()).command;
        const int greedy = g.greedy(fs.values().data());
        int taken = -1;
        for (int i = 0; i < m.info.actions.size(); ++i)
          if (m.info.actions.actions[i].v == c.v && m.info.actions.actions[i].w == c.w) taken = i;
        ASSERT_GE(taken, 0);
        if (taken != greedy) {
          ++overrides;
          const auto [g_safe, g_clear] = lastsInCopy(env, m, fs, greedy, s);
          const auto [t_safe, t_clear] = lastsInCopy(env, m, fs, taken, s);
          EXPECT_LE(g_clear, s.horizon) << "overrode a greedy action that lasts the horizon, clear";
          if (g_safe > s.horizon) {
            EXPECT_GT(t_clear, s.horizon) << "left a safe greedy action for one not clear";
          }
          EXPECT_GE(t_safe, std::min(g_safe, s.horizon + 1));
        }
        ++decisions;
        const StepResult r = env.step(c);
        if (r.terminated || r.truncated) break;
        fs.push(r.observation);
      }
    }
    EXPECT_GT(overrides, 0);
    EXPECT_GT(decisions, 4 * s.horizon);
  }
  // Without the world (reset instead of start) the shield has nothing to predict in: the
  // greedy policy, as the plain controller.
  ShieldSettings s;
  s.on = true;
  ShieldedDqn shielded(m, s), plain(m);
  FrameStack fs(3);
  fs.reset(env.reset(hard, 9));
  shielded.reset(hard, env.leader(), 9);
  plain.reset(hard, env.leader(), 9);
  for (int k = 0; k < 20; ++k) {
    const Command a = shielded.command(env.view()).command, b = plain.command(env.view()).command;
    ASSERT_EQ(a.v, b.v);
    ASSERT_EQ(a.w, b.w);
    const StepResult r = env.step(a);
    if (r.terminated || r.truncated) break;
  }
  ShieldSettings bad;
  bad.on = true, bad.horizon = 0;
  EXPECT_THROW(ShieldedDqn(m, bad), std::invalid_argument);
  ShieldSettings nan_wait;
  nan_wait.on = true, nan_wait.wait_m = std::nan("");
  EXPECT_THROW(ShieldedDqn(m, nan_wait), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

/// One shielded episode on hard: how it ended, the decisions with the pair more than `apart_m`
/// apart, and how many of those drove no faster than `slow_mps`.
struct WaitCount {
  Outcome outcome;
  int apart = 0, slow = 0;
};

WaitCount countWaiting(const LoadedModel& m, const ShieldSettings& s, uint64_t seed, double apart_m, double slow_mps) {
  ShieldedDqn c(m, s);
  FormationEnv env;
  env.reset(buildRoom(fixedRoom("hard")), seed);
  fb::startEpisode(c, env, seed);
  WaitCount w;
  StepResult r;
  do {
    const bool far = env.pairDistance() > apart_m;
    const Command cmd = c.command(env.view()).command;
    w.apart += far, w.slow += far && cmd.v <= slow_mps;
    r = env.step(cmd);
  } while (!r.terminated && !r.truncated);
  w.outcome = r.outcome;
  return w;
}

/// The intervention count is the number of decisions where the shielded leader's command is not
/// the one an unshielded twin, fed the same observations, takes; every shielded decision counts.
TEST(DqnController, InterventionsAreTheDecisionsWhereTheShieldChangedTheGreedyAction) {
  const auto dir = tempDir("model_interventions");
  LoadedModel m = loadModel(savedModel(dir));
  ShieldSettings s;
  s.on = true, s.horizon = 6, s.hold = 2;
  ShieldedDqn shielded(m, s), twin(m);
  FormationEnv env;
  const Map hard = buildRoom(fixedRoom("hard"));
  env.reset(hard, 3);
  fb::startEpisode(shielded, env, 3);
  fb::startEpisode(twin, env, 3);
  int decisions = 0, changed = 0;
  StepResult r;
  do {
    const LeaderView v = env.view();
    const Command c = shielded.command(v).command, g = twin.command(v).command;
    changed += c.v != g.v || c.w != g.w;
    ++decisions;
    r = env.step(c);
  } while (!r.terminated && !r.truncated);
  EXPECT_EQ(shielded.stats().shielded, decisions);
  EXPECT_EQ(shielded.stats().interventions, changed);
  EXPECT_GT(changed, 0) << "an untrained network behind the shield is overridden somewhere";
  EXPECT_EQ(twin.stats().shielded, 0);
  fb::startEpisode(shielded, env, 4);
  EXPECT_EQ(shielded.stats().interventions, 0) << "a new episode starts the count anew";
  std::filesystem::remove_all(dir);
}

TEST(DqnController, ShieldThatWaitsDrivesNoFasterThanTheFollowerWhileThePairIsApart) {
  // The 0.5 m/s suite leader outruns its follower; with wait = 0.3 m, whenever the pair is more
  // than d_des + 0.3 m apart and the slow actions are safe, it takes one no faster than the follower.
  LoadedModel m = loadModel("data/models/leader_suite.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.3;
  const FollowerSettings f;
  const WaitCount w = countWaiting(m, s, 3, f.d_des_m + s.wait_m, f.v_max_mps);
  EXPECT_EQ(w.outcome, Outcome::kSuccess);
  EXPECT_GT(w.apart, 20);
  EXPECT_GE(w.slow, w.apart - 2);  // a fast action only where no slow one lasts the horizon
}

TEST(DqnController, ShieldThatWaitsAtASpeedOfItsOwnDrivesNoFasterThanIt) {
  // A leader capped at 0.4 m/s is never faster than its follower's 0.45; with wait_speed = 0.31
  // it takes one of the table's 0.309 m/s actions or slower while the pair is apart, where
  // without the wait it mostly drives faster.
  LoadedModel m = loadModel("data/models/speed/v04-seed-1/leader_last.pt");
  const double apart_m = FollowerSettings{}.d_des_m + 0.2;
  ShieldSettings s;
  s.on = true;
  const WaitCount plain = countWaiting(m, s, 5, apart_m, 0.31);
  EXPECT_EQ(plain.outcome, Outcome::kSuccess);
  EXPECT_GT(plain.apart - plain.slow, 10);  // without the wait: faster than 0.31 m/s while apart
  s.wait_m = 0.2, s.wait_speed_mps = 0.31;
  const WaitCount w = countWaiting(m, s, 5, apart_m, 0.31);
  EXPECT_EQ(w.outcome, Outcome::kSuccess);
  EXPECT_GT(w.apart, 10);
  EXPECT_GE(w.slow, w.apart - 2);  // a faster action only where no slow one lasts the horizon
  ShieldSettings bad = s;
  bad.wait_speed_mps = -0.1;
  EXPECT_THROW(ShieldedDqn(m, bad), std::invalid_argument);
}

/// One decision of a drive: its number, whether the pair was more than d_des + wait apart, and
/// the command.
struct Decision {
  int at;
  bool apart;
  Command cmd;
};

/// `m` behind the shield `s` (with the reach `reach_m`) through one episode of `map` from `seed`,
/// in a world that observes as the model was trained to; the episode's outcome into `outcome`.
std::vector<Decision> drive(const LoadedModel& m, const ShieldSettings& s, const Map& map, uint64_t seed,
                            Outcome& outcome, double reach_m = 0.0) {
  const double apart_m = FollowerSettings{}.d_des_m + s.wait_m;
  ShieldedDqn c(m, s, reach_m);
  EnvSettings es;
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  env.reset(map, seed);
  fb::startEpisode(c, env, seed);
  std::vector<Decision> out;
  StepResult r;
  do {
    out.push_back({env.decision(), env.pairDistance() > apart_m, c.command(env.view()).command});
    r = env.step(out.back().cmd);
  } while (!r.terminated && !r.truncated);
  outcome = r.outcome;
  return out;
}

/// The same through hard, seed 5.
std::vector<Decision> driveHard(const LoadedModel& m, const ShieldSettings& s, Outcome& outcome) {
  return drive(m, s, buildRoom(fixedRoom("hard")), 5, outcome);
}

TEST(LimitReach, ShortensFarOffsetsAndGoalsKeepingTheirDirection) {
  Observation o(36);
  for (size_t i = 0; i < o.size(); ++i) o[i] = 0.01f * static_cast<float>(i);
  o[0] = 0.6f, o[1] = -0.8f, o[2] = 1.5f;  // the waypoint 1.0 away, the goal 1.5
  Observation near = o;
  limitReach(near, 2.0);
  EXPECT_EQ(near, o);
  Observation far = o;
  limitReach(far, 0.5);
  EXPECT_FLOAT_EQ(far[0], 0.3f);
  EXPECT_FLOAT_EQ(far[1], -0.4f);
  EXPECT_FLOAT_EQ(far[2], 0.5f);
  for (size_t i = 3; i < o.size(); ++i) EXPECT_EQ(far[i], o[i]) << i;
  Observation between = o;
  limitReach(between, 1.2);  // the waypoint within reach, the goal beyond it
  EXPECT_EQ(between[0], o[0]);
  EXPECT_EQ(between[1], o[1]);
  EXPECT_FLOAT_EQ(between[2], 1.2f);
}

TEST(DqnController, ReachChangesOnlyWhatLiesBeyondIt) {
  // On hard (9.5 x 8 m) every waypoint and the goal lie within 30 m: the shipped leader with
  // reach=30 drives as without one, decision for decision; with reach=2 it drives otherwise.
  LoadedModel m = loadModel("data/models/leader.pt");
  const ShieldSettings off;
  const Map hard = buildRoom(fixedRoom("hard"));
  Outcome a, b, c;
  const auto plain = drive(m, off, hard, 5, a), far = drive(m, off, hard, 5, b, 30.0), near = drive(m, off, hard, 5, c, 2.0);
  ASSERT_EQ(plain.size(), far.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(plain[k].cmd.v, far[k].cmd.v) << k;
    EXPECT_EQ(plain[k].cmd.w, far[k].cmd.w) << k;
  }
  EXPECT_EQ(a, b);
  bool differs = plain.size() != near.size();
  for (size_t k = 0; !differs && k < plain.size(); ++k) differs = plain[k].cmd.v != near[k].cmd.v || plain[k].cmd.w != near[k].cmd.w;
  EXPECT_TRUE(differs);
  EXPECT_THROW(ShieldedDqn(m, off, -1.0), std::invalid_argument);
  EXPECT_THROW(ShieldedDqn(m, off, std::nan("")), std::invalid_argument);
}

TEST(DqnController, ReachCarriesTheShippedLeaderAcrossARoomLargerThanItsTraining) {
  // data/maps/large (24 x 16 m, the goal 23 m along the reference path; no training room is
  // wider than 14 m): the network alone mostly times out, following the walls; seen at most 6 m
  // away, the gate and the goal draw it straight through.
  LoadedModel m = loadModel("data/models/leader.pt");
  const Map large = loadMap("data/maps/large/two_rooms_24x16.yaml");
  int plain = 0, reached = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    Outcome a, b;
    drive(m, ShieldSettings{}, large, seed, a);
    drive(m, ShieldSettings{}, large, seed, b, 6.0);
    plain += a == Outcome::kSuccess, reached += b == Outcome::kSuccess;
  }
  EXPECT_LE(plain, 4);
  EXPECT_GE(reached, 9);
}

TEST(DqnController, ShieldThatPacesSlowsTheChosenActionAlongItsOwnArc) {
  // With pace=1 the wait keeps the network's choice and slows it: while the pair is apart every
  // command is no faster than wait_speed and has the curvature of an action of the table.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true;
  const std::vector<Command>& table = m.info.actions.actions;
  int apart = 0, scaled = 0, off_arc = 0, fast = 0;
  Outcome outcome;
  for (const auto& [at, far, cmd] : driveHard(m, s, outcome)) {
    const bool in_table = std::any_of(table.begin(), table.end(), [&](const Command& a) { return a.v == cmd.v && a.w == cmd.w; });
    const bool on_arc = std::any_of(table.begin(), table.end(), [&](const Command& a) {
      return std::abs(a.v) > std::abs(cmd.v) && std::abs(a.w * cmd.v - a.v * cmd.w) < 1e-9;  // same w / v, slower
    });
    apart += far, fast += far && std::abs(cmd.v) > 0.31 + 1e-9;
    scaled += far && !in_table && on_arc, off_arc += !in_table && !on_arc;
  }
  EXPECT_EQ(outcome, Outcome::kSuccess);
  EXPECT_GT(apart, 10);
  EXPECT_EQ(fast, 0);
  EXPECT_GT(scaled, apart / 2);  // mostly a faster action of the table, slowed
  EXPECT_EQ(off_arc, 0);
  ShieldSettings no_wait;
  no_wait.on = true, no_wait.pace = true;
  EXPECT_THROW(ShieldedDqn(m, no_wait), std::invalid_argument);
}

TEST(DqnController, HurryEndsTheWaitOnceTheEpisodeRunsLong) {
  // With hurry=H the wait is off once H of the episode's time limit has passed: on hard, paced
  // with hurry=0.1 (from decision 40 on), the leader drives faster than wait_speed while the
  // pair is apart, and never before decision 40, when the pair is apart too.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true, s.hurry = 0.1;
  const int from = static_cast<int>(std::ceil(s.hurry * EnvSettings{}.max_decisions));
  int apart_before = 0, fast_before = 0, fast_after = 0;
  Outcome outcome;
  for (const auto& [at, far, cmd] : driveHard(m, s, outcome)) {
    const bool fast = far && std::abs(cmd.v) > 0.31 + 1e-9;
    (at < from ? fast_before : fast_after) += fast;
    apart_before += far && at < from;
  }
  EXPECT_GT(apart_before, 5);
  EXPECT_EQ(fast_before, 0);
  EXPECT_GT(fast_after, 5);
  ShieldSettings bad = s;
  bad.hurry = std::nan("");
  EXPECT_THROW(ShieldedDqn(m, bad), std::invalid_argument);
}

/// Successes of `c` in the episodes `episodes` of compare's seed 1 (episode i in room(i)), with
/// the model's guidance and sensing; `off_table`, when given, counts the commands the model's
/// action table lacks; `follower_clear`, when given, gets each episode's least follower rim
/// clearance.
int episodeSuccesses(ShieldedDqn& c, const LoadedModel& m, const std::vector<int>& episodes,
                     const std::function<Map(int)>& room, int* off_table = nullptr,
                     std::vector<double>* follower_clear = nullptr) {
  EnvSettings es;
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  const auto& table = m.info.actions.actions;
  int ok = 0;
  for (int i : episodes) {
    const Map map = room(i);
    const uint64_t seed = episodeSeed(1, i);
    env.reset(map, seed);
    fb::startEpisode(c, env, seed);
    StepResult r;
    double least = env.followerClearance();
    do {
      const Command cmd = c.command(env.view()).command;
      if (off_table)
        *off_table += std::none_of(table.begin(), table.end(), [&](const Command& a) { return a.v == cmd.v && a.w == cmd.w; });
      r = env.step(cmd);
      least = std::min(least, env.followerClearance());
    } while (!r.terminated && !r.truncated);
    ok += r.outcome == Outcome::kSuccess;
    if (follower_clear) follower_clear->push_back(least);
  }
  return ok;
}

/// The same in the committed suite (`compare --maps suite`: episode i in room i mod 300).
int suiteSuccesses(ShieldedDqn& c, const LoadedModel& m, const std::vector<int>& episodes, int* off_table = nullptr) {
  return episodeSuccesses(c, m, episodes, [](int i) {
    char name[64];
    std::snprintf(name, sizeof name, "data/maps/suite/suite-%05d.yaml", i % 300 + 1);
    return loadMap(name);
  }, off_table);
}

TEST(DqnController, ShieldKeepsTheSuiteLeadersFollowerSafeWhereTheNetworkAloneFails) {
  // Twenty suite episodes (compare's seed 1) that leader_suite.pt alone failed in its committed
  // results and on the machine the test was written on; a machine whose CPU rounds the
  // network's sums differently may rescue a few. With the shield, nearly all succeed.
  LoadedModel m = loadModel("data/models/leader_suite.pt");
  ShieldSettings on;
  on.on = true;
  ShieldedDqn plain(m), shielded(m, on);
  const std::vector<int> episodes{1, 4, 7, 9, 10, 12, 19, 21, 22, 24, 25, 26, 28, 29, 32, 36, 37, 38, 44, 47};
  const int plain_ok = suiteSuccesses(plain, m, episodes), shielded_ok = suiteSuccesses(shielded, m, episodes);
  EXPECT_LE(plain_ok, 10);
  EXPECT_GE(shielded_ok, 17);
}

TEST(StallRecovery, StartsAfterItsStallAndEndsOnceTheTrackerHasGainedGround) {
  // A leader that stays put is stalled after `after` decisions; the tracker's commands, driven
  // without obstacles in the way (unicycle kinematics), gain gain_m along the hard room's path
  // well within `drive` decisions, which ends the recovery.
  const Map hard = buildRoom(fixedRoom("hard"));
  FormationEnv env;
  env.reset(hard, 3);
  RecoverySettings s;
  s.on = true;
  StallRecovery r(s);
  ASSERT_TRUE(r.reset(hard, env.leader()));
  Pose2 p = env.leader();
  for (int k = 1; k < s.after; ++k) {
    r.observe(p);
    ASSERT_FALSE(r.recovering()) << "decision " << k;
  }
  r.observe(p);
  ASSERT_TRUE(r.recovering());
  const double from = r.progress();
  int driven = 0;
  while (r.recovering() && driven < s.drive) {
    const Command c = r.command(p);
    EXPECT_LE(std::abs(c.v), s.speed_mps + 1e-12);
    EXPECT_LE(std::abs(c.w), 1.0);
    p = integrateUnicycle(p, c.v, c.w, 0.2);
    r.observe(p);
    ++driven;
  }
  EXPECT_FALSE(r.recovering());
  EXPECT_LT(driven, s.drive);  // ended by its gain, not by its time
  EXPECT_GE(r.progress() - from, s.gain_m);
}

TEST(DqnController, MarginLagKeepsTheMarginFromTurningTheLeaderAway) {
  // Four generated suite-family rooms (make_maps --family suite --seed 5001, the tuning rooms;
  // compare's episodes 15, 51, 90 and 100) where the shield's margin of 0.15 m keeps the shipped
  // network from the way on and times out; preferring the margin only while a candidate keeps up
  // with the first collision-free one's path progress (within 0.1 m) brings it through.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.recovery.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true, s.margin_m = 0.15;
  const std::vector<int> episodes{15, 51, 90, 100};
  const auto room = [](int i) { return suiteMap(5001 + static_cast<uint64_t>(i % 300)); };
  ShieldedDqn no_lag(m, s);
  s.margin_lag_m = 0.1;
  ShieldedDqn lag(m, s);
  EXPECT_LE(episodeSuccesses(no_lag, m, episodes, room), 1);
  EXPECT_GE(episodeSuccesses(lag, m, episodes, room), 3);
  ShieldSettings bad = s;
  bad.margin_lag_m = std::nan("");
  EXPECT_THROW(ShieldedDqn(m, bad), std::invalid_argument);
}

TEST(DqnController, BerthWindowWidensTheFollowersClearance) {
  // Four tuning rooms (make_maps --family suite --seed 5001; compare's episodes 61, 120, 142 and
  // 149) where the shipped network behind the shield with the recovery and the paced wait
  // succeeds with its follower 0.002-0.13 m from the map at the closest; taking, among the
  // first four collision-free candidates in order of Q, the one whose follower keeps the widest
  // predicted clearance gives it 0.18-0.30 m and still succeeds (on the machine the test was
  // written on; another CPU's rounding may move an episode). Counting both robots' clearance
  // instead widens it as well.
  LoadedModel m = loadModel("data/models/leader.pt");
  ShieldSettings s;
  s.on = true, s.recovery.on = true, s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true;
  const std::vector<int> episodes{61, 120, 142, 149};
  const auto room = [](int i) { return suiteMap(5001 + static_cast<uint64_t>(i % 300)); };
  ShieldedDqn narrow(m, s);
  s.berth_rank = 4;
  ShieldedDqn wide(m, s);
  std::vector<double> narrow_clear, wide_clear;
  EXPECT_GE(episodeSuccesses(narrow, m, episodes, room, nullptr, &narrow_clear), 3);
  EXPECT_GE(episodeSuccesses(wide, m, episodes, room, nullptr, &wide_clear), 3);
  const auto mean = [](const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); };
  EXPECT_LT(mean(narrow_clear), 0.1);
  EXPECT_GT(mean(wide_clear), mean(narrow_clear) + 0.1);
  s.berth_pair = true;  // both robots' berth: 0.16-0.24 m for the follower here
  ShieldedDqn pair(m, s);
  std::vector<double> pair_clear;
  EXPECT_GE(episodeSuccesses(pair, m, episodes, room, nullptr, &pair_clear), 3);
  EXPECT_GT(mean(pair_clear), mean(narrow_clear) + 0.1);
  ShieldSettings bad = s;
  bad.berth_m = -0.1;
  EXPECT_THROW(ShieldedDqn(m, bad), std::invalid_argument);
}

TEST(DqnController, StallRecoveryFreesLeadersTheShieldLeavesStalled) {
  // Six suite episodes (compare's seed 1) in which a 0.45 m/s leader-safety network behind the
  // shield timed out in its committed results, its leader stalled in the start room, and with
  // the recovery succeeded (on the machine the test was written on; another CPU's rounding may
  // move an episode or two). The recovery drives the tracker's commands, which the action
  // table does not hold.
  LoadedModel m = loadModel("data/models/speed/v045-leader-buffer-seed-1/leader.pt");
  ShieldSettings on;
  on.on = true;
  ShieldSettings rec = on;
  rec.recovery.on = true;
  ShieldedDqn plain(m, on), recovering(m, rec);
  const std::vector<int> episodes{74, 102, 292, 428, 441, 536};
  int tracker_commands = 0;
  const int plain_ok = suiteSuccesses(plain, m, episodes);
  const int recovered_ok = suiteSuccesses(recovering, m, episodes, &tracker_commands);
  EXPECT_LE(plain_ok, 2);
  EXPECT_GE(recovered_ok, 4);
  EXPECT_GT(tracker_commands, 6);
}

TEST(StallRecovery, TurnsTowardATargetBehindOrBacksTowardItWithReverse) {
  // In the open room the path runs straight along +x from the start region's centre: facing +x
  // the tracker drives ahead at its speed; facing -x it backs along the path, or without
  // reverse turns on the spot.
  const auto dir = tempDir("recovery_open");
  const Map open = loadMap(openMapFile(dir));
  const Pose2 ahead{1.5, 2.0, 0.0}, behind{1.5, 2.0, M_PI};
  RecoverySettings s;
  s.on = true, s.reverse = false;
  StallRecovery fwd(s);
  ASSERT_TRUE(fwd.reset(open, ahead));
  const Command go = fwd.command(ahead), turn = fwd.command(behind);
  EXPECT_NEAR(go.v, s.speed_mps, 1e-9);
  EXPECT_NEAR(go.w, 0.0, 1e-9);
  EXPECT_EQ(turn.v, 0.0);
  EXPECT_EQ(std::abs(turn.w), 1.0);
  s.reverse = true;
  StallRecovery back(s);
  ASSERT_TRUE(back.reset(open, behind));
  const Command rev = back.command(behind);
  EXPECT_NEAR(rev.v, -s.speed_mps, 1e-9);
  EXPECT_NEAR(rev.w, 0.0, 1e-9);
  // Switched off it never starts.
  RecoverySettings off;
  StallRecovery none(off);
  EXPECT_FALSE(none.reset(open, ahead));
  for (int k = 0; k < 3 * off.after; ++k) none.observe(ahead);
  EXPECT_FALSE(none.recovering());
  std::filesystem::remove_all(dir);
}

/// Max relative difference of the fast forward's Q-values from LibTorch's over `x` ([n, in]),
/// and the number of argmax disagreements that are not exact ties within 1e-5.
std::pair<double, int> compareForward(QNetwork& net, const std::vector<float>& x, int n) {
  GreedyNetwork fast(net);
  torch::NoGradGuard g;
  net->eval();
  const torch::Tensor in = torch::from_blob(const_cast<float*>(x.data()), {n, fast.inputs()});
  const torch::Tensor ref = net->forward(in).contiguous();
  std::vector<float> q(static_cast<size_t>(n) * fast.actions());
  fast.qValues(x.data(), n, q.data());
  const std::vector<int> a = fast.greedy(x.data(), n);
  const float* r = ref.data_ptr<float>();
  double worst = 0;
  int wrong = 0;
  for (int i = 0; i < n; ++i) {
    int best = 0;
    for (int k = 0; k < fast.actions(); ++k) {
      const float rv = r[i * fast.actions() + k], fv = q[i * fast.actions() + k];
      worst = std::max(worst, std::abs(double(fv) - rv) / (1.0 + std::abs(rv)));
      if (rv > r[i * fast.actions() + best]) best = k;
    }
    if (a[i] != best && std::abs(r[i * fast.actions() + a[i]] - r[i * fast.actions() + best]) > 1e-5f) ++wrong;
  }
  return {worst, wrong};
}

TEST(GreedyNetwork, MatchesLibTorchOnRandomObservations) {
  for (bool dueling : {true, false}) {
    torch::manual_seed(dueling ? 4 : 5);
    QNetworkOptions o;
    o.dueling = dueling;
    QNetwork net(o);
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    const int n = 50000;
    std::vector<float> x(static_cast<size_t>(n) * o.inputs);
    for (auto& v : x) v = u(rng);
    const auto [worst, wrong] = compareForward(net, x, n);
    EXPECT_LE(worst, 1e-4) << "dueling " << dueling;
    EXPECT_EQ(wrong, 0) << "dueling " << dueling;
  }
}

TEST(GreedyNetwork, MatchesTheShippedModelOnRecordedObservations) {
  // Observations of real hard and generalization episodes driven by the shipped leader.
  LoadedModel m = loadModel("data/models/leader.pt");
  GreedyNetwork fast(m.net);
  EnvSettings es;  // the world the model was trained to observe
  es.guidance = m.info.guidance, es.sensing = m.info.sensing;
  FormationEnv env(es);
  FrameStack fs(m.info.stack, m.info.observation_size);
  std::vector<float> x;
  const Map hard = buildRoom(fixedRoom("hard"));
  for (int ep = 0; static_cast<int64_t>(x.size()) < 50000 * fast.inputs(); ++ep) {
    const Map map = ep % 2 ? hard : generalizationMap(static_cast<uint64_t>(ep));
    fs.reset(env.reset(map, static_cast<uint64_t>(ep)));
    for (;;) {
      x.insert(x.end(), fs.values().begin(), fs.values().end());
      const StepResult r = env.step(m.info.actions.actions[fast.greedy(fs.values().data())]);
      if (r.terminated || r.truncated) break;
      fs.push(r.observation);
    }
  }
  const int n = static_cast<int>(x.size() / fast.inputs());
  const auto [worst, wrong] = compareForward(m.net, x, n);
  EXPECT_LE(worst, 1e-4);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(n, 50000);
}

TEST(GreedyNetwork, FollowsOtherArchitectures) {
  torch::manual_seed(7);
  QNetworkOptions o;
  o.inputs = 36, o.hidden = 17, o.layers = 2, o.head = 9, o.actions = 5;
  QNetwork net(o);
  std::mt19937 rng(8);
  // Widths that leave a narrower last panel (17 -> 24, 9 -> 16, 5 -> 8 outputs), and batches of
  // 1, 2 and 3k + 1 samples: every path of the kernel.
  for (int n : {1, 2, 301}) {
    std::vector<float> x(36 * n);
    for (auto& v : x) v = std::uniform_real_distribution<float>(-2, 2)(rng);
    const auto [worst, wrong] = compareForward(net, x, n);
    EXPECT_LE(worst, 1e-4) << n;
    EXPECT_EQ(wrong, 0) << n;
  }
}

}  // namespace
}  // namespace fb
