#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "eval/evaluator.hpp"
#include "eval/registry.hpp"
#include "eval/report.hpp"
#include "eval/statistics.hpp"
#include "planners/reeds_shepp_planner.hpp"

namespace fb {
namespace {

TEST(Statistics, WilsonIntervalsAreHandComputed) {
  const Interval a = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_NEAR(a.hi, 0.27753, 1e-5);
  const Interval b = wilsonInterval(5, 10);
  EXPECT_NEAR(b.lo, 0.23659, 1e-5);
  EXPECT_NEAR(b.hi, 0.76341, 1e-5);
  const Interval c = wilsonInterval(500, 500);
  EXPECT_NEAR(c.lo, 0.99238, 1e-5);
  EXPECT_DOUBLE_EQ(c.hi, 1.0);
  const Interval none = wilsonInterval(0, 0);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.hi, 1.0);
}

TEST(Statistics, MeanStdAndMcNemar) {
  const MeanStd m = meanStd({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_TRUE(std::isnan(meanStd({}).mean));
  EXPECT_NEAR(mcnemarExactP(0, 10), 2.0 / 1024.0, 1e-12);
  EXPECT_NEAR(mcnemarExactP(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemarExactP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
}

TEST(Registry, ParsesListsWithParameters) {
  const auto specs = parseControllerList("dqn,apf:waypoints=1,ompl:planner=BITstar,time=0.5");
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].name, "dqn");
  EXPECT_EQ(specs[1].params.at("waypoints"), "1");
  EXPECT_EQ(specs[2].name, "ompl");
  EXPECT_EQ(specs[2].params.at("planner"), "BITstar");
  EXPECT_EQ(specs[2].params.at("time"), "0.5");
  EXPECT_EQ(specs[2].text, "ompl:planner=BITstar,time=0.5");
  EXPECT_THROW(parseControllerList(""), std::invalid_argument);
  EXPECT_THROW(parseControllerSpec("apf:oops"), std::invalid_argument);
}

TEST(Registry, AKeyGivenTwiceIsRefusedNamingIt) {
  try {
    parseControllerList("dqn:shield=1,wait=0.5,wait=0.8");
    FAIL() << "a key given twice was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'wait' is given twice"), std::string::npos) << e.what();
  }
}

TEST(Registry, QuotesAndEscapesCarryCommasAndColonsInValues) {
  auto l = parseControllerList(R"(dqn:model="runs/a,b:c/x.pt",shield=1,apf,dqn:model=runs/d\,e\:f/y.pt)");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].params.at("model"), "runs/a,b:c/x.pt");
  EXPECT_EQ(l[0].params.at("shield"), "1");
  EXPECT_EQ(l[1].name, "apf");
  EXPECT_EQ(l[2].params.at("model"), "runs/d,e:f/y.pt");
  EXPECT_EQ(figureLabel(l[0]), "dqn x:shield=1");
  EXPECT_EQ(parseControllerSpec(R"(dqn:model=a\\b)").params.at("model"), "a\\b");
  EXPECT_THROW(parseControllerList(R"(dqn:model="open)"), std::invalid_argument);
  EXPECT_THROW(parseControllerList("dqn:model=end\\"), std::invalid_argument);
}

TEST(Registry, FigureLabelsNameTheModelAndKeepTheOtherParameters) {
  EXPECT_EQ(figureLabel(parseControllerSpec("ompl:predict=1")), "ompl:predict=1");
  EXPECT_EQ(figureLabel(parseControllerSpec("dqn:shield=1")), "dqn:shield=1");
  EXPECT_EQ(figureLabel(parseControllerSpec("dqn:model=data/models/leader_suite.pt")), "dqn leader_suite");
  // two settings of one model are two curves
  EXPECT_EQ(figureLabel(parseControllerSpec("dqn:model=runs/a/leader.pt,shield=1,wait=0.5")), "dqn leader:shield=1,wait=0.5");
  EXPECT_EQ(figureLabel(parseControllerSpec("dqn:shield=1,model=m/x.pt,recover=1")), "dqn x:shield=1,recover=1");
}

TEST(Registry, UnknownNamesAndParametersListWhatExists) {
  const ControllerRegistry r = builtinControllers();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"dqn", "apf", "ompl"}));
  try {
    r.find("mpc");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dqn, apf, ompl"), std::string::npos) << e.what();
  }
  try {
    r.effectiveParams(parseControllerSpec("ompl:speeed=1"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner"), std::string::npos) << e.what();
  }
  const Params p = r.effectiveParams(parseControllerSpec("ompl:time=0.5"));
  EXPECT_EQ(p.at("time"), "0.5");
  EXPECT_EQ(p.at("planner"), "RRTstar");  // defaults filled in
  ControllerContext ctx;
  EXPECT_THROW(r.create(parseControllerSpec("ompl:time=-1"), ctx), std::invalid_argument);
  EXPECT_THROW(r.create(parseControllerSpec("ompl:time=nan"), ctx), std::invalid_argument);
  EXPECT_THROW(r.create(parseControllerSpec("ompl:planner=Magic"), ctx), std::invalid_argument);
  EXPECT_THROW(r.create(parseControllerSpec("apf:waypoints=2"), ctx), std::invalid_argument);
}

TEST(Registry, ANewControllerIsOneEntry) {
  struct Straight : Controller {
    void reset(const Map&, const Pose2&, uint64_t) override {}
    ControlOutput command(const LeaderView&) override { return {{0.3, 0.0}, ControlStatus::kOk}; }
  };
  ControllerRegistry r = builtinControllers();
  r.add({"straight", "drives straight", {}, [](const Params&, const ControllerContext&) -> std::unique_ptr<Controller> {
           return std::make_unique<Straight>();
         }});
  EvalOptions o;
  o.episodes = 4;
  o.threads = 2;
  const auto res = runEpisodes(r, parseControllerSpec("straight"), {}, resolveMapSet("hard", "data"), o);
  ASSERT_EQ(res.size(), 4u);
  for (const auto& e : res) EXPECT_EQ(e.outcome, Outcome::kLeaderCollision);  // into the inner wall
}

TEST(Evaluator, ResultsDoNotDependOnTheThreadCount) {
  const ControllerRegistry r = builtinControllers();
  const MapSet maps = resolveMapSet("generalization", "data");
  EvalOptions o;
  o.episodes = 8;
  o.record_trajectories = 0;
  o.threads = 1;
  const auto one = runEpisodes(r, parseControllerSpec("apf:waypoints=1"), {}, maps, o);
  o.threads = 3;
  const auto three = runEpisodes(r, parseControllerSpec("apf:waypoints=1"), {}, maps, o);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(one[i].outcome, three[i].outcome);
    EXPECT_EQ(one[i].decisions, three[i].decisions);
    EXPECT_DOUBLE_EQ(one[i].final_dist_m, three[i].final_dist_m);
    EXPECT_EQ(one[i].map_name, three[i].map_name);
  }
  // OMPL too: planners and samplers are seeded per episode, the iteration budget binds.
  o.episodes = 3;
  o.threads = 1;
  const ControllerSpec ompl = parseControllerSpec("ompl:time=60,checks=400");
  const auto p1 = runEpisodes(r, ompl, {}, maps, o);
  o.threads = 3;
  const auto p3 = runEpisodes(r, ompl, {}, maps, o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(p1[i].outcome, p3[i].outcome);
    EXPECT_EQ(p1[i].decisions, p3[i].decisions);
    EXPECT_DOUBLE_EQ(p1[i].leader_path_m, p3[i].leader_path_m);
  }
}

/// A leader that drives a fixed arc: v 0.4 m/s, w 0.15 rad/s.
struct Arc : Controller {
  void reset(const Map&, const Pose2&, uint64_t) override {}
  ControlOutput command(const LeaderView&) override { return {{0.4, 0.15}, ControlStatus::kOk}; }
};

ControllerRegistry withArc() {
  ControllerRegistry r = builtinControllers();
  r.add({"arc", "a fixed arc", {}, [](const Params&, const ControllerContext&) -> std::unique_ptr<Controller> {
           return std::make_unique<Arc>();
         }});
  return r;
}

TEST(Evaluator, EpisodeMetricsMatchAnIndependentReplay) {
  // The evaluator's per-episode metrics against the same episode replayed here, step by step,
  // and the summary against statistics computed here from those episodes.
  const ControllerRegistry r = withArc();
  const MapSet maps = resolveMapSet("hard", "data");
  EvalOptions o;
  o.episodes = 6;
  o.threads = 2;
  o.record_trajectories = 6;
  const auto res = runEpisodes(r, parseControllerSpec("arc"), {}, maps, o);
  std::vector<double> err_means;
  for (const auto& e : res) {
    FormationEnv env(o.env);
    env.setFollowerDelay(o.delay);
    const Map m = maps.map_for(e.index, episodeSeed(o.seed, e.index));
    env.reset(m, episodeSeed(o.seed, e.index));
    double path = 0, err_sum = 0, err_max = 0, fclear = env.followerClearance(), buffer_s = 0;
    int n = 0;
    StepResult st;
    do {
      const Vec2 before = env.leader().position();
      st = env.step({0.4, 0.15});
      ++n;
      path += (env.leader().position() - before).norm();
      const double err = std::abs(env.pairDistance() - 0.9);
      err_sum += err, err_max = std::max(err_max, err);
      fclear = std::min(fclear, env.followerClearance());
      if (env.followerObstacleDistance() < 0.4) buffer_s += 0.2;
    } while (!st.terminated && !st.truncated);
    EXPECT_EQ(e.outcome, st.outcome);
    EXPECT_EQ(e.decisions, n);
    EXPECT_NEAR(e.time_s, 0.2 * n, 1e-12);
    EXPECT_NEAR(e.leader_path_m, path, 1e-12);
    EXPECT_NEAR(e.formation_err_mean_m, err_sum / n, 1e-12);
    EXPECT_NEAR(e.formation_err_max_m, err_max, 1e-12);
    EXPECT_NEAR(e.follower_min_clear_m, fclear, 1e-12);
    EXPECT_NEAR(e.follower_buffer_s, buffer_s, 1e-9);
    EXPECT_NEAR(e.final_dist_m, (env.leader().position() - m.goal.position).norm(), 1e-12);
    ASSERT_EQ(e.leader_traj.size(), static_cast<size_t>(n) + 1);
    EXPECT_EQ(e.leader_traj.back().x, env.leader().x);
    err_means.push_back(e.formation_err_mean_m);
  }
  const RunSummary s = summarize(res);
  EXPECT_EQ(s.episodes, 6);
  double mean = 0;
  for (double v : err_means) mean += v / 6;
  EXPECT_NEAR(s.formation_err_m.mean, mean, 1e-12);
  int collided = 0;
  for (const auto& e : res) collided += e.outcome == Outcome::kLeaderCollision;
  EXPECT_EQ(s.counts[1], collided);
  EXPECT_EQ(s.counts[0], 0);
  EXPECT_EQ(s.time_s.n, 0) << "time is averaged over successes only";
  const std::string json = summaryJson({s});
  EXPECT_NE(json.find("\"format\": \"formation-bench-summary/1\""), std::string::npos);
}

TEST(Evaluator, SummaryStatisticsAreHandComputed) {
  std::vector<EpisodeResult> res(4);
  const Outcome outcomes[4] = {Outcome::kSuccess, Outcome::kSuccess, Outcome::kTimeout, Outcome::kFollowerCollision};
  const double times[4] = {10.0, 14.0, 80.0, 5.0};
  for (int i = 0; i < 4; ++i) res[i].outcome = outcomes[i], res[i].time_s = times[i], res[i].final_dist_m = i;
  const RunSummary s = summarize(res);
  EXPECT_EQ(s.counts[0], 2);
  EXPECT_EQ(s.counts[2], 1);
  EXPECT_EQ(s.counts[4], 1);
  EXPECT_DOUBLE_EQ(s.time_s.mean, 12.0);  // successes only
  EXPECT_NEAR(s.time_s.std, std::sqrt(8.0), 1e-12);  // sample standard deviation of {10, 14}
  EXPECT_DOUBLE_EQ(s.final_dist_m.mean, 1.5);
  // Wilson 95% interval of 2 / 4: centre (p + z^2/2n) / (1 + z^2/n).
  const double z = 1.959963984540054, n = 4, p = 0.5;
  const double c = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double h = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  EXPECT_NEAR(s.intervals[0].lo, c - h, 1e-9);
  EXPECT_NEAR(s.intervals[0].hi, c + h, 1e-9);
}

TEST(Evaluator, TwoControllersMeetIdenticalStartsAndMaps) {
  const ControllerRegistry r = withArc();
  const MapSet maps = resolveMapSet("generalization", "data");
  EvalOptions o;
  o.episodes = 8;
  o.record_trajectories = 8;
  const auto a = runEpisodes(r, parseControllerSpec("arc"), {}, maps, o);
  o.threads = 1;
  const auto b = runEpisodes(r, parseControllerSpec("apf:waypoints=1"), {}, maps, o);
  std::set<double> xs;
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(mapToYaml(maps.map_for(i, a[i].seed)), mapToYaml(maps.map_for(i, b[i].seed)));
    EXPECT_EQ(a[i].leader_traj[0].x, b[i].leader_traj[0].x);
    EXPECT_EQ(a[i].leader_traj[0].theta, b[i].leader_traj[0].theta);
    EXPECT_EQ(a[i].follower_traj[0].y, b[i].follower_traj[0].y);
    xs.insert(a[i].leader_traj[0].x);
  }
  EXPECT_EQ(xs.size(), 8u) << "episodes differ from each other";
}

TEST(Evaluator, MapSetsResolveAndRefuseBadInput) {
  EXPECT_EQ(resolveMapSet("hard", "data").map_for(0, 1).name, "hard");
  const MapSet g = resolveMapSet("generalization", "data");
  EXPECT_NE(mapToYaml(g.map_for(0, 1)), mapToYaml(g.map_for(0, 2)));
  EXPECT_EQ(mapToYaml(g.map_for(0, 1)), mapToYaml(g.map_for(5, 1)));  // the seed defines the map
  const MapSet v = resolveMapSet("varied", "data");
  EXPECT_EQ(mapToYaml(v.map_for(0, 3)), mapToYaml(v.map_for(7, 3)));
  int away_from_right = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) away_from_right += v.map_for(0, seed).goal.position.x() < 8.0;
  EXPECT_GT(away_from_right, 15);  // about 3 in 4 varied maps have their door in another wall
  EXPECT_THROW(resolveMapSet("/no/such/map.yaml", "data"), MapError);
  const auto dir = std::filesystem::temp_directory_path() / ("fb_empty_maps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_THROW(resolveMapSet(dir.string(), "data"), MapError);
  std::ofstream(dir / "broken.yaml") << "format: formation-bench-map/1\nname: x\n";
  EXPECT_THROW(resolveMapSet(dir.string(), "data"), MapError);
  std::filesystem::remove_all(dir);
}

TEST(Report, PairedComparisonCountsDiscordantEpisodes) {
  std::vector<EpisodeResult> a(4), b(4);
  const Outcome S = Outcome::kSuccess, T = Outcome::kTimeout;
  const Outcome oa[4] = {S, S, T, T}, ob[4] = {S, T, S, T};
  for (int i = 0; i < 4; ++i) {
    a[i].outcome = oa[i], b[i].outcome = ob[i];
    a[i].follower_min_clear_m = 0.1 * (i + 1), b[i].follower_min_clear_m = 0.05 * (i + 1);
    a[i].formation_err_mean_m = 1.0 + i, b[i].formation_err_mean_m = 0.5 + i;
  }
  const PairedComparison p = pairedComparison(a, b);
  EXPECT_EQ(p.both, 1);
  // clearance and formation error only over the episode both succeed in (episode 0)
  EXPECT_DOUBLE_EQ(p.both_follower_clear_a_m, 0.1);
  EXPECT_DOUBLE_EQ(p.both_follower_clear_b_m, 0.05);
  EXPECT_DOUBLE_EQ(p.both_formation_err_a_m, 1.0);
  EXPECT_DOUBLE_EQ(p.both_formation_err_b_m, 0.5);
  a.push_back(a[0]), b.push_back(b[0]);
  a.back().follower_min_clear_m = 0.3, a.back().formation_err_mean_m = 2.0;
  const PairedComparison two = pairedComparison(a, b);
  EXPECT_EQ(two.both, 2);
  EXPECT_DOUBLE_EQ(two.both_follower_clear_a_m, 0.2);
  EXPECT_DOUBLE_EQ(two.both_formation_err_a_m, 1.5);
  EXPECT_DOUBLE_EQ(two.both_formation_err_b_m, 0.5);
  a.pop_back(), b.pop_back();
  EXPECT_EQ(p.a_only, 1);
  EXPECT_EQ(p.b_only, 1);
  EXPECT_EQ(p.neither, 1);
  EXPECT_DOUBLE_EQ(p.p_value, 1.0);
  // summary.json records every pair of runs on the same map set and delay, and no others.
  RunSummary ra, rb, rc;
  ra.label = "x", rb.label = "y", rc.label = "z";
  ra.maps = rb.maps = rc.maps = "hard";
  ra.delay = rb.delay = 4;
  rc.delay = 2;
  const auto recs = pairedRecords({ra, rb, rc}, {a, b, b});
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs[0].a, 0u);
  EXPECT_EQ(recs[0].b, 1u);
  const std::string json = summaryJson({ra, rb, rc}, recs);
  EXPECT_NE(json.find("\"paired\": [\n  {\"a\": \"x\", \"b\": \"y\", \"maps\": \"hard\", \"delay\": 4, \"episodes\": 4, "
                      "\"a_only\": 1, \"b_only\": 1, \"both\": 1, \"neither\": 1, \"mcnemar_p\": 1, "
                      "\"both_follower_min_clearance_m\": [0.1, 0.05], \"both_formation_error_m\": [1, 0.5]}"),
            std::string::npos)
      << json;
  EXPECT_NE(summaryJson({ra}).find("\"paired\": []}"), std::string::npos);
  EXPECT_EQ(jsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"");
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

// Every planner `ompl:planner=` accepts is seeded per episode: the same episodes give the same
// results whatever the thread count (a planner drawing from OMPL's unseeded global generator
// would differ between the two runs, which draw those seeds in another order).
class EveryListedPlannerIsRepeatable : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryListedPlannerIsRepeatable, SameResultsWithOneAndTwoThreads) {
  const ControllerRegistry r = builtinControllers();
  const MapSet maps = resolveMapSet("easy", "data");
  EvalOptions o;
  o.episodes = 2;
  o.record_trajectories = 0;
  const ControllerSpec spec = parseControllerSpec("ompl:planner=" + GetParam() + ",checks=1000");
  o.threads = 1;
  const auto one = runEpisodes(r, spec, {}, maps, o);
  o.threads = 2;
  const auto two = runEpisodes(r, spec, {}, maps, o);
  for (int i = 0; i < o.episodes; ++i) {
    EXPECT_EQ(one[i].outcome, two[i].outcome) << "episode " << i;
    EXPECT_EQ(one[i].decisions, two[i].decisions) << "episode " << i;
    EXPECT_EQ(one[i].plans, two[i].plans) << "episode " << i;
    EXPECT_DOUBLE_EQ(one[i].leader_path_m, two[i].leader_path_m) << "episode " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Ompl, EveryListedPlannerIsRepeatable, ::testing::ValuesIn(omplPlannerNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace fb

namespace fb {
namespace {

/// A leader that asks for path guidance and drives toward the waypoint it is given.
struct PathPursuer : Controller {
  std::vector<Vec2>* seen;
  explicit PathPursuer(std::vector<Vec2>* s) : seen(s) {}
  void reset(const Map&, const Pose2&, uint64_t) override {}
  ControlOutput command(const LeaderView& v) override {
    seen->push_back(v.waypoint);
    const Vec2 d = v.waypoint - v.pose.position();
    const double err = wrapAngle(std::atan2(d.y(), d.x()) - v.pose.theta);
    return {{0.3, std::clamp(2.0 * err, -1.0, 1.0)}, ControlStatus::kOk};
  }
  std::optional<GuidanceSettings> guidance() const override { return GuidanceSettings{Guidance::kPath, 0.6}; }
};

TEST(Evaluator, TheWorldGuidesEachLeaderAsItAsks) {
  std::vector<Vec2> seen;
  ControllerRegistry r = builtinControllers();
  r.add({"pursuer", "pursues path guidance", {}, [&](const Params&, const ControllerContext&) -> std::unique_ptr<Controller> {
           return std::make_unique<PathPursuer>(&seen);
         }});
  const MapSet maps = resolveMapSet("hard", "data");
  EvalOptions o;
  o.episodes = 1;
  o.threads = 1;
  const auto res = runEpisodes(r, parseControllerSpec("pursuer"), {}, maps, o);
  ASSERT_GE(seen.size(), 2u);
  // The first waypoint is 0.6 m along hard's reference path from the leader's start, not the
  // midpoint of its first gate (the gate guidance the evaluator's settings give by default).
  FormationEnv env(EnvSettings{});
  const Map m = maps.map_for(0, episodeSeed(o.seed, 0));
  env.reset(m, episodeSeed(o.seed, 0));
  EXPECT_GT((seen.front() - env.waypoint()).norm(), 0.2);
  EnvSettings path;
  path.guidance = {Guidance::kPath, 0.6};
  FormationEnv guided(path);
  guided.reset(m, episodeSeed(o.seed, 0));
  EXPECT_LT((seen.front() - guided.waypoint()).norm(), 1e-12);
  EXPECT_EQ(res[0].decisions, static_cast<int>(seen.size()));
}

}  // namespace
}  // namespace fb
