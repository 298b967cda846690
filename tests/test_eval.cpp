#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "eval/evaluator.hpp"
#include "eval/registry.hpp"
#include "eval/report.hpp"
#include "eval/statistics.hpp"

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
  const ControllerSpec ompl = parseControllerSpec("ompl:time=60,iterations=400");
  const auto p1 = runEpisodes(r, ompl, {}, maps, o);
  o.threads = 3;
  const auto p3 = runEpisodes(r, ompl, {}, maps, o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(p1[i].outcome, p3[i].outcome);
    EXPECT_EQ(p1[i].decisions, p3[i].decisions);
    EXPECT_DOUBLE_EQ(p1[i].leader_path_m, p3[i].leader_path_m);
  }
}

TEST(Evaluator, EpisodeMetricsAndSummary) {
  const ControllerRegistry r = builtinControllers();
  EvalOptions o;
  o.episodes = 6;
  const auto res = runEpisodes(r, parseControllerSpec("apf:waypoints=1"), {}, resolveMapSet("easy", "data"), o);
  const RunSummary s = summarize(res);
  EXPECT_EQ(s.episodes, 6);
  int total = 0;
  for (int c : s.counts) total += c;
  EXPECT_EQ(total, 6);
  for (const auto& e : res) {
    EXPECT_GT(e.decisions, 0);
    EXPECT_NEAR(e.time_s, 0.2 * e.decisions, 1e-9);
    EXPECT_GE(e.formation_err_max_m, e.formation_err_mean_m);
    EXPECT_GT(e.leader_path_m, 0.0);
    if (e.outcome == Outcome::kSuccess) {
      EXPECT_LE(e.final_dist_m, 0.3 + 1e-9);
    }
  }
  EXPECT_FALSE(res[0].leader_traj.empty());  // the first episode is recorded
  EXPECT_TRUE(res[1].leader_traj.empty());
  const std::string json = summaryJson({s});
  EXPECT_NE(json.find("\"format\": \"formation-bench-summary/1\""), std::string::npos);
  EXPECT_NE(json.find("\"success_rate\""), std::string::npos);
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
  for (int i = 0; i < 4; ++i) a[i].outcome = oa[i], b[i].outcome = ob[i];
  const PairedComparison p = pairedComparison(a, b);
  EXPECT_EQ(p.both, 1);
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
                      "\"a_only\": 1, \"b_only\": 1, \"both\": 1, \"neither\": 1, \"mcnemar_p\": 1}"),
            std::string::npos)
      << json;
  EXPECT_NE(summaryJson({ra}).find("\"paired\": []}"), std::string::npos);
  EXPECT_EQ(jsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"");
}

}  // namespace
}  // namespace fb
