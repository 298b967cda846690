#include <gtest/gtest.h>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>

#include "baselines/apf_controller.hpp"
#include "collision/collision_world.hpp"
#include "planners/ompl_controller.hpp"
#include "planners/path_tracker.hpp"
#include "shield/follower_shield.hpp"
#include "planners/reeds_shepp_distance.hpp"
#include "planners/reeds_shepp_planner.hpp"
#include "planners/se2_nearest_neighbors.hpp"
#include "world/formation_env.hpp"
#include "world/path_guide.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace fb {
namespace {

Map trapMap() {
  Map m;
  m.name = "trap";
  m.bounds_min = {0, 0};
  m.bounds_max = {8, 4};
  m.obstacles = {{{4.0, 2.0}, {0.1, 3.0}, 0.0}};  // a wall between start and goal
  m.goal = {{6.0, 2.0}, 0.3};
  return m;
}

TEST(Apf, ProgressStatusTellsStuckFromOscillating) {
  ApfSettings s;
  std::deque<Vec2> still, swing, moving;
  for (int i = 0; i < s.window; ++i) {
    still.push_back({1.0 + 1e-4 * i, 1.0});
    swing.push_back({1.0 + (i % 2 ? 0.1 : -0.1), 1.0});
    moving.push_back({1.0 + 0.02 * i, 1.0});
  }
  EXPECT_EQ(progressStatus(s, still), ControlStatus::kStuck);
  EXPECT_EQ(progressStatus(s, swing), ControlStatus::kOscillating);
  EXPECT_EQ(progressStatus(s, moving), ControlStatus::kOk);
  still.pop_back();
  EXPECT_EQ(progressStatus(s, still), ControlStatus::kOk);  // not enough history yet
}

TEST(Apf, HeadsForTheGoalInTheOpen) {
  ApfSettings s;
  const std::vector<double> lidar(21, 3.0), angles(21, 0.0);
  const Command c = apfCommand(s, {0, 0, 0}, {2.0, 2.0}, lidar, angles, nullptr);
  EXPECT_NEAR(c.w, s.k_w * M_PI / 4, 1e-12);
  EXPECT_NEAR(c.v, s.v_max_mps * std::cos(M_PI / 4), 1e-12);
}

TEST(Apf, ReportsBeingTrappedByALocalMinimumAndNeverHangs) {
  FormationEnv env;
  const Map m = trapMap();
  env.reset(m, {2.0, 2.0, 0.0}, {1.2, 2.0, 0.0});
  ApfController apf;
  apf.reset(m, env.leader(), 0);
  std::string failure;
  StepResult r;
  do {
    const ControlOutput out = apf.command(env.view());
    ASSERT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.w));
    if (out.status != ControlStatus::kOk && failure.empty()) failure = controlStatusName(out.status);
    r = env.step(out.command);
  } while (!r.terminated && !r.truncated);
  EXPECT_NE(r.outcome, Outcome::kSuccess);
  EXPECT_TRUE(failure == "stuck" || failure == "oscillating") << failure;
  EXPECT_LT(env.leader().x, 4.0);  // still on the start side of the wall
}

TEST(Tracker, FollowsAStraightPathAndStopsAtItsEnd) {
  std::vector<Pose2> path;
  for (int i = 0; i <= 100; ++i) path.push_back({0.02 * i, 0.0, 0.0});
  PathTracker t;
  t.setPath(withDirections(path));
  EXPECT_EQ(t.segments(), 1);
  Pose2 p{0.0, 0.15, 0.0};
  const Command first = t.command(p);
  EXPECT_GT(first.v, 0.0);
  EXPECT_LT(first.w, 0.0);  // turns toward the path below
  for (int k = 0; k < 200 && !t.done(); ++k) {
    const Command c = t.command(p);
    p = integrateUnicycle(p, c.v, c.w, 0.05);
  }
  EXPECT_TRUE(t.done());
  EXPECT_NEAR(p.x, 2.0, 0.1);
  EXPECT_NEAR(p.y, 0.0, 0.05);
}

TEST(Tracker, HandlesACuspByReversing) {
  std::vector<Pose2> path;
  for (int i = 0; i <= 50; ++i) path.push_back({0.02 * i, 0.0, 0.0});       // forward to x = 1
  for (int i = 1; i <= 25; ++i) path.push_back({1.0 - 0.02 * i, 0.0, 0.0});  // back to x = 0.5
  const TrackedPath tp = withDirections(path);
  EXPECT_EQ(tp.direction.front(), 1);
  EXPECT_EQ(tp.direction.back(), -1);
  PathTracker t;
  t.setPath(tp);
  EXPECT_EQ(t.segments(), 2);
  Pose2 p{0.0, 0.0, 0.0};
  bool reversed = false;
  for (int k = 0; k < 400 && !t.done(); ++k) {
    const Command c = t.command(p);
    if (c.v < 0) reversed = true;
    p = integrateUnicycle(p, c.v, c.w, 0.05);
  }
  EXPECT_TRUE(reversed);
  EXPECT_TRUE(t.done());
  EXPECT_NEAR(p.x, 0.5, 0.1);
}

TEST(ReedsShepp, PlanOnEasyIsCollisionFreeAndReachesTheGoal) {
  const Map easy = buildRoom(fixedRoom("easy"));
  PlannerSettings s;
  s.time_s = 30.0;
  ReedsSheppPlanner planner(easy, s);
  const Pose2 start{2.0, 1.5, M_PI / 2};
  const PlanResult r = planner.plan(start, 7);
  ASSERT_TRUE(r.solved) << r.status;
  ASSERT_GT(r.path.size(), 10u);
  auto world = makeCollisionWorld("bullet", easy.obstacles);
  for (const Pose2& q : r.path) ASSERT_GT(world->clearance({q.position(), 0.15}), 0.0) << q.x << "," << q.y;
  EXPECT_LT((r.path.back().position() - easy.goal.position).norm(), 0.15);
  EXPECT_LT((r.path.front().position() - start.position()).norm(), 1e-9);
  EXPECT_GT(r.length_m, (easy.goal.position - start.position()).norm());
  // The same seed gives the same plan.
  const PlanResult again = planner.plan(start, 7);
  ASSERT_EQ(again.path.size(), r.path.size());
  EXPECT_DOUBLE_EQ(again.path[r.path.size() / 2].x, r.path[r.path.size() / 2].x);
}

TEST(ReedsShepp, FollowerAwarePlanKeepsTheVirtualTargetClear) {
  const Map hard = buildRoom(fixedRoom("hard"));
  PlannerSettings s;
  s.time_s = 30.0;
  s.follower_aware = true;
  ReedsSheppPlanner planner(hard, s);
  const Pose2 start{4.0, 1.8, M_PI / 2};
  const PlanResult r = planner.plan(start, 3);
  ASSERT_TRUE(r.solved) << r.status;
  auto world = makeCollisionWorld("fcl", hard.obstacles);
  for (const Pose2& q : r.path) {
    if ((q.position() - start.position()).norm() <= s.follower_exempt_m) continue;
    EXPECT_GE(world->clearance({virtualTarget(q, 0.9), 0.0}), s.follower_clearance_m - 0.03);
  }
}

/// The fast Reeds-Shepp distance equals OMPL's to rounding on pairs of every kind a planner
/// meets: far apart, close, the same position turned (pure rotation, the longest short paths),
/// identical, and states a tree steers to (on OMPL's path from the first state, where several
/// words tie). With a bound it returns the distance when shorter, else infinity.
TEST(ReedsShepp, FastDistanceEqualsOmplsToRounding) {
  namespace ob = ompl::base;
  for (const double rho : {0.5, 1.3}) {
    ob::ReedsSheppStateSpace space(rho);
    ob::State* a = space.allocState();
    ob::State* b = space.allocState();
    auto* p = a->as<ob::SE2StateSpace::StateType>();
    auto* q = b->as<ob::SE2StateSpace::StateType>();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-4.0, 4.0), small(-0.3, 0.3), yaw(-M_PI, M_PI), t01(0.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 60000; ++i) {
      p->setXY(u(rng), u(rng));
      p->setYaw(yaw(rng));
      switch (i % 5) {
        case 0: q->setXY(u(rng), u(rng)); q->setYaw(yaw(rng)); break;
        case 1: q->setXY(p->getX() + small(rng), p->getY() + small(rng)); q->setYaw(yaw(rng)); break;
        case 2: q->setXY(p->getX(), p->getY()); q->setYaw(yaw(rng)); break;
        case 3: space.copyState(b, a); break;
        default: {
          ob::State* far = space.allocState();
          far->as<ob::SE2StateSpace::StateType>()->setXY(u(rng), u(rng));
          far->as<ob::SE2StateSpace::StateType>()->setYaw(yaw(rng));
          space.interpolate(a, far, t01(rng), b);
          space.freeState(far);
        }
      }
      const double want = space.distance(a, b);
      const double got = reedsSheppDistance(p->getX(), p->getY(), p->getYaw(), q->getX(), q->getY(), q->getYaw(), rho);
      ASSERT_NEAR(got, want, 1e-12 * (1.0 + want)) << "rho " << rho << " pair " << i << " kind " << i % 5 << std::setprecision(17) << " " << p->getX() << " " << p->getY() << " " << p->getYaw() << " " << q->getX() << " " << q->getY() << " " << q->getYaw();
      worst = std::max(worst, std::abs(got - want));
      const double above = reedsSheppDistance(p->getX(), p->getY(), p->getYaw(), q->getX(), q->getY(), q->getYaw(), rho, want * 1.01 + 1e-9);
      ASSERT_EQ(above, got) << "a bound above the distance must not change it";
      if (want > 1e-6) {
        const double cut = reedsSheppDistance(p->getX(), p->getY(), p->getYaw(), q->getX(), q->getY(), q->getYaw(), rho, want * 0.99);
        ASSERT_TRUE(std::isinf(cut)) << "a bound below the distance gives infinity, got " << cut;
      }
    }
    std::cout << "rho " << rho << ": largest difference from OMPL " << worst << " m\n";
    space.freeState(a);
    space.freeState(b);
  }
}

/// Drives a path's segments from the origin with heading 0 (units of the turning radius).
std::array<double, 3> driveSegments(const ReedsSheppSegments& seg) {
  double x = 0.0, y = 0.0, yaw = 0.0;
  for (int i = 0; i < seg.count; ++i) {
    const double v = seg.length[static_cast<size_t>(i)];
    switch (seg.kind[static_cast<size_t>(i)]) {
      case ReedsSheppSegments::Kind::kLeft: x += std::sin(yaw + v) - std::sin(yaw), y += std::cos(yaw) - std::cos(yaw + v), yaw += v; break;
      case ReedsSheppSegments::Kind::kRight: x += std::sin(yaw) - std::sin(yaw - v), y += std::cos(yaw - v) - std::cos(yaw), yaw -= v; break;
      case ReedsSheppSegments::Kind::kStraight: x += v * std::cos(yaw), y += v * std::sin(yaw); break;
    }
  }
  return {x, y, yaw};
}

/// The fast solver's path (what the planner's motion checks follow) ends at the goal and is as
/// long as the fast distance and as OMPL's path. It is OMPL's path, word and segment lengths,
/// unless another word is as long (a tie, common among the C|C|C words, which OMPL breaks by its
/// order of words and by rounding); every one of OMPL's 18 path types is met as an exact match.
TEST(ReedsShepp, FastPathEndsAtTheGoalAndIsOmplsPath) {
  namespace ob = ompl::base;
  ob::ReedsSheppStateSpace space(1.0);
  ob::State* a = space.allocState();
  ob::State* b = space.allocState();
  auto* q = b->as<ob::SE2StateSpace::StateType>();
  a->as<ob::SE2StateSpace::StateType>()->setXY(0.0, 0.0);
  a->as<ob::SE2StateSpace::StateType>()->setYaw(0.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0), small(-0.3, 0.3), yaw(-M_PI, M_PI);
  int same_word = 0, ties = 0;
  const int n = 60000;
  std::array<int, 18> types_seen{};
  for (int i = 0; i < n; ++i) {
    const bool near = i % 3 == 1, turned = i % 3 == 2;
    q->setXY(turned ? 0.0 : near ? small(rng) : u(rng), turned ? 0.0 : near ? small(rng) : u(rng));
    q->setYaw(yaw(rng));
    const double x = q->getX(), y = q->getY(), phi = q->getYaw();
    const ReedsSheppSegments seg = reedsSheppPath(x, y, phi);
    ASSERT_GT(seg.count, 0);
    double total = 0.0;
    for (int k = 0; k < seg.count; ++k) total += std::abs(seg.length[static_cast<size_t>(k)]);
    const double len = reedsSheppLength(x, y, phi);
    ASSERT_NEAR(total, len, 1e-12 * (1.0 + len)) << "pair " << i;
    const auto end = driveSegments(seg);
    ASSERT_NEAR(end[0], x, 1e-9) << "pair " << i;
    ASSERT_NEAR(end[1], y, 1e-9) << "pair " << i;
    ASSERT_NEAR(std::remainder(end[2] - phi, 2.0 * M_PI), 0.0, 1e-9) << "pair " << i;
    const auto want = space.reedsShepp(a, b);
    ASSERT_NEAR(total, want.length(), 1e-12 * (1.0 + len)) << "pair " << i;
    bool same = true;
    for (int k = 0; k < 5; ++k) {
      const auto kind = k < seg.count ? seg.kind[static_cast<size_t>(k)] : ReedsSheppSegments::Kind::kStraight;
      const auto rs = want.type_[k];
      const bool kind_same = k >= seg.count ? rs == ob::ReedsSheppStateSpace::RS_NOP
                             : kind == ReedsSheppSegments::Kind::kLeft ? rs == ob::ReedsSheppStateSpace::RS_LEFT
                             : kind == ReedsSheppSegments::Kind::kRight ? rs == ob::ReedsSheppStateSpace::RS_RIGHT
                                                                         : rs == ob::ReedsSheppStateSpace::RS_STRAIGHT;
      const double l = k < seg.count ? seg.length[static_cast<size_t>(k)] : 0.0;
      same = same && kind_same && std::abs(l - want.length_[k]) < 1e-9;
    }
    if (same) {
      ++same_word;
      ++types_seen[static_cast<size_t>((want.type_ - ob::ReedsSheppStateSpace::reedsSheppPathType[0]) / 5)];
    } else {
      ++ties;  // another word of the same length (asserted above)
    }
  }
  std::cout << "fast path = OMPL's path on " << same_word << " of " << n << " goals, a tie on " << ties << "\n";
  EXPECT_GE(same_word, n / 2);
  for (size_t k = 0; k < types_seen.size(); ++k) EXPECT_GT(types_seen[k], 0) << "path type " << k << " never met";
  space.freeState(a);
  space.freeState(b);
}

/// A tree node as the bounded search sees it: a planner's Motion with its SE(2) state.
struct TestMotion {
  ompl::base::State* state;
};

/// The bounded neighbour search returns what a brute-force scan under the Reeds-Shepp distance
/// returns, in the same order, for k and radius queries and for queries among clustered states
/// (where headings, not positions, separate the neighbours).
TEST(ReedsShepp, BoundedNeighbourSearchEqualsBruteForce) {
  namespace ob = ompl::base;
  const double rho = 0.5;
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(rho);
  ob::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(9.0);
  space->setBounds(b);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 9.0), near(3.0, 3.6), yaw(-M_PI, M_PI);
  std::vector<TestMotion> motions(600);
  for (size_t i = 0; i < motions.size(); ++i) {
    motions[i].state = space->allocState();
    auto* q = motions[i].state->as<ob::SE2StateSpace::StateType>();
    const bool cluster = i % 3 == 0;
    q->setXY(cluster ? near(rng) : u(rng), cluster ? near(rng) : u(rng));
    q->setYaw(yaw(rng));
  }
  auto dist = [&](TestMotion* const& a, TestMotion* const& c) { return space->distance(a->state, c->state); };
  Se2BoundedNearestNeighbors<TestMotion*> nn(rho);
  nn.setDistanceFunction(dist);
  for (size_t i = 1; i < motions.size(); ++i) nn.add(&motions[i]);
  TestMotion* query = &motions[0];
  std::vector<TestMotion*> all(nn.size());
  nn.list(all);
  std::stable_sort(all.begin(), all.end(), [&](TestMotion* a, TestMotion* c) { return dist(a, query) < dist(c, query); });
  for (size_t k : {1u, 7u, 60u, 400u, 2000u}) {
    std::vector<TestMotion*> got;
    nn.nearestK(query, k, got);
    ASSERT_EQ(got.size(), std::min(k, all.size())) << k;
    for (size_t j = 0; j < got.size(); ++j) ASSERT_EQ(got[j], all[j]) << "k " << k << " rank " << j;
  }
  EXPECT_EQ(nn.nearest(query), all.front());
  for (double r : {0.3, 1.0, 2.5}) {
    std::vector<TestMotion*> got;
    nn.nearestR(query, r, got);
    const size_t want = static_cast<size_t>(std::count_if(all.begin(), all.end(), [&](TestMotion* m) { return dist(m, query) <= r; }));
    ASSERT_EQ(got.size(), want) << r;
    for (size_t j = 0; j < got.size(); ++j) ASSERT_EQ(got[j], all[j]) << "r " << r << " rank " << j;
  }
  for (double r : {0.8, 2.5}) {  // a radius for nearestK: the k nearest of those closer than it
    nn.setNearestKRadius(r);
    const size_t closer = static_cast<size_t>(std::count_if(all.begin(), all.end(), [&](TestMotion* m) { return dist(m, query) < r; }));
    ASSERT_GT(closer, 7u) << r;
    ASSERT_LT(closer, 400u) << r;
    for (size_t k : {1u, 7u, 400u}) {
      std::vector<TestMotion*> got;
      nn.nearestK(query, k, got);
      ASSERT_EQ(got.size(), std::min(k, closer)) << "k " << k << " r " << r;
      for (size_t j = 0; j < got.size(); ++j) ASSERT_EQ(got[j], all[j]) << "k " << k << " r " << r << " rank " << j;
    }
  }
  nn.setNearestKRadius(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(nn.remove(all.front()));
  EXPECT_FALSE(nn.remove(all.front()));
  EXPECT_EQ(nn.nearest(query), all[1]);
  for (auto& m : motions) space->freeState(m.state);
}

/// rs_solver=exact (bounded neighbour search, remembered distances, one Reeds-Shepp solution per
/// motion check, RRT*'s search cut at its range) plans exactly what OMPL's defaults plan: same
/// poses, bit for bit, for RRT*, RRT and RRTConnect, plain and follower-aware, on three rooms of
/// different kinds; and RRT* once more at the 1,000 iterations compare runs, where the tree
/// outgrows k and the k nearest are a part of it.
TEST(ReedsShepp, ExactSolverPlansExactlyWhatOmplDefaultsPlan) {
  // Plans with s (rs_solver=exact) and with OMPL's defaults; true when both solved.
  auto samePlan = [](const Map& map, PlannerSettings s, const Pose2& start, const std::string& what) {
    s.rs_solver = "exact";
    PlannerSettings old = s;
    old.rs_solver = "ompl";
    const PlanResult a = ReedsSheppPlanner(map, s).plan(start, 9);
    const PlanResult b = ReedsSheppPlanner(map, old).plan(start, 9);
    EXPECT_EQ(a.solved, b.solved) << what;
    EXPECT_EQ(a.path.size(), b.path.size()) << what;
    for (size_t i = 0; i < std::min(a.path.size(), b.path.size()); ++i) {
      EXPECT_EQ(a.path[i].x, b.path[i].x) << what << " pose " << i;
      EXPECT_EQ(a.path[i].y, b.path[i].y) << what << " pose " << i;
      EXPECT_EQ(a.path[i].theta, b.path[i].theta) << what << " pose " << i;
      if (a.path[i].x != b.path[i].x || a.path[i].y != b.path[i].y || a.path[i].theta != b.path[i].theta) break;
    }
    EXPECT_EQ(a.length_m, b.length_m) << what;
    return a.solved;
  };
  FormationEnv env;
  const std::vector<Map> maps = {buildRoom(fixedRoom("hard")), buildRoom(fixedRoom("medium")),
                                 suiteMap(5)};
  int solved = 0, compared = 0;
  for (const std::string planner : {"RRTstar", "RRT", "RRTConnect"}) {
    for (size_t m = 0; m < maps.size(); ++m) {
      env.reset(maps[m], 100 + m);
      for (const bool aware : {false, true}) {
        PlannerSettings s;
        s.planner = planner;
        s.ptc_checks = planner == "RRTstar" ? 250 : 2000;
        s.follower_aware = aware;
        solved += samePlan(maps[m], s, env.leader(),
                           planner + " map " + std::to_string(m) + (aware ? " follower-aware" : ""));
        ++compared;
      }
    }
  }
  EXPECT_GE(solved, compared / 2) << "too few plans solved to compare paths";
  env.reset(maps[0], 100);
  EXPECT_TRUE(samePlan(maps[0], PlannerSettings{}, env.leader(), "RRTstar, 1,000 iterations, hard"));
}

/// Two plans from the same seed in one process: the same poses, bit for bit; `solved` says
/// whether the first found a path.
bool samePlanTwice(ReedsSheppPlanner& planner, const Pose2& start, uint32_t seed, bool* solved = nullptr) {
  const PlanResult a = planner.plan(start, seed), b = planner.plan(start, seed);
  if (solved) *solved = a.solved;
  if (a.solved != b.solved || a.path.size() != b.path.size()) return false;
  for (size_t i = 0; i < a.path.size(); ++i)
    if (a.path[i].x != b.path[i].x || a.path[i].y != b.path[i].y || a.path[i].theta != b.path[i].theta) return false;
  return true;
}

/// Every listed planner plans the same twice from the same seed in one process. OMPL hands each
/// generator it makes the next seed of a process-wide sequence, so a generator that a planner
/// does not seed draws other numbers in the second plan.
TEST(ReedsShepp, EveryListedPlannerPlansTheSameTwiceInOneProcess) {
  const Map map = buildRoom(fixedRoom("medium"));
  FormationEnv env;
  env.reset(map, 4);
  int solved = 0;
  for (const std::string& name : omplPlannerNames()) {
    PlannerSettings s;
    s.planner = name;
    s.ptc_checks = 400;
    ReedsSheppPlanner planner(map, s);
    bool ok = false;
    EXPECT_TRUE(samePlanTwice(planner, env.leader(), 5, &ok)) << name;
    solved += ok;
  }
  EXPECT_GE(solved, 10) << "too few plans solved to compare paths";
}

/// KPIECE1, BKPIECE1 and LBKPIECE1 pick cells and motions with their grids' own generators, which
/// OMPL does not seed (planners/seeded_kpiece.hpp seeds them). Unseeded, about one pair of plans
/// in twelve differed here (the first solution ends their search, so most plans never draw where
/// it matters): 72 pairs on three rooms.
TEST(ReedsShepp, KpieceGridsDrawTheSameInEveryPlan) {
  FormationEnv env;
  for (const std::string room : {"easy", "medium", "hard"}) {
    const Map map = buildRoom(fixedRoom(room));
    for (int e = 0; e < 8; ++e) {
      env.reset(map, 10 + e);
      for (const std::string name : {"KPIECE1", "BKPIECE1", "LBKPIECE1"}) {
        PlannerSettings s;
        s.planner = name;
        ReedsSheppPlanner planner(map, s);
        EXPECT_TRUE(samePlanTwice(planner, env.leader(), 5)) << name << " on " << room << ", start " << e;
      }
    }
  }
}

/// The follower-predicting planner behind the shield: its predictions restart from what the
/// leader senses, so a command the shield changed never leaves its prediction world in a state
/// the world does not have (it once stepped a copy with its own command, which ended the copy in
/// a collision the world never had, and a replan then predicted from an ended state).
TEST(OmplController, BehindTheShieldItPredictsFromTheSensedState) {
  OmplSettings o;
  o.predict_follower = true;
  o.planner.ptc_checks = 300;
  ShieldSettings s;
  s.on = true;
  s.recovery.on = true;
  ShieldedController shielded(std::make_unique<OmplController>(o), s, "ompl");
  FormationEnv env;
  int plans = 0, changed = 0;
  for (uint64_t e = 0; e < 6; ++e) {
    env.reset(suiteMap(7001 + e), e);
    fb::startEpisode(shielded, env, e);
    StepResult r;
    do r = env.step(shielded.command(env.view()).command);
    while (!r.terminated && !r.truncated);
    plans += shielded.stats().plans;
    changed += shielded.stats().interventions;
  }
  EXPECT_GE(plans, 6);
  EXPECT_GT(changed, 0);
}

/// APF builds its obstacle world with the evaluator's backend, not a fixed one.
TEST(Apf, UsesTheWorldsCollisionBackend) {
  const Map map = buildRoom(fixedRoom("hard"));
  for (const std::string backend : {"fcl", "bullet"}) {
    EnvSettings es;
    es.collision_backend = backend;
    FormationEnv env(es);
    env.reset(map, 3);
    ApfController apf;
    fb::startEpisode(apf, env, 3);
    EXPECT_EQ(apf.backend(), backend);
  }
}

/// A route from a point of the start region begins at that point, not at the region's centre.
TEST(PathGuide, BuildFromStartsWhereTheRobotStands) {
  const Map map = buildRoom(fixedRoom("hard"));
  const Vec2 at{map.start.x[0] + 0.1, map.start.y[0] + 0.1};
  PathGuide g;
  ASSERT_TRUE(g.buildFrom(map, at, 0.1));
  EXPECT_LT((g.at(0.0) - at).norm(), 1e-6);
}

/// The member that planners/seeded_kpiece.hpp seeds is the grid's own generator (fails loudly if
/// OMPL's layout moves it).
TEST(SeededKpiece, ReachesTheGridGeneratorOfThisOmpl) { EXPECT_TRUE(kpieceGridSeedingHolds()); }

TEST(ReedsShepp, UnknownPlannerIsAnErrorListingTheKnownOnes) {
  try {
    ReedsSheppPlanner p(Map{}, PlannerSettings{"NoSuchPlanner"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("RRTstar"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("LazyPRMstar"), std::string::npos);
  }
}

TEST(OmplController, DrivesTheEasyMapToTheGoal) {
  const Map easy = buildRoom(fixedRoom("easy"));
  OmplSettings s;
  s.planner.time_s = 30.0;
  OmplController c(s);
  FormationEnv env;
  env.reset(easy, 11);
  c.reset(easy, env.leader(), 11);
  StepResult r;
  do r = env.step(c.command(env.view()).command);
  while (!r.terminated && !r.truncated);
  EXPECT_NE(r.outcome, Outcome::kLeaderCollision);
  EXPECT_LT((env.leader().position() - easy.goal.position).norm(), 1.0);
  EXPECT_GE(c.stats().plans, 1);
  EXPECT_GT(c.stats().planning_time_s, 0.0);
}

/// The follower-predicting planner's prediction is what happens: in suite rooms, an episode
/// whose plan was predicted to succeed and that needed no replan succeeds in the real world after
/// the predicted number of decisions, and one predicted to fail fails the same way. Across the
/// rooms the prediction also changes plans (some first plans were predicted to fail).
TEST(OmplController, PredictedFollowerTraceIsWhatHappens) {
  OmplSettings s;
  s.predict_follower = true;
  s.predict_attempts = 3;
  s.planner.ptc_checks = 300;
  int checked = 0, replaced = 0;
  for (uint64_t room = 1; room <= 6; ++room) {
    const Map map = suiteMap(room);
    OmplController c(s);
    FormationEnv env;
    env.reset(map, room);
    fb::startEpisode(c, env, room);
    const Prediction predicted = c.lastPrediction();
    const int plans_at_start = c.stats().plans;
    replaced += plans_at_start > 1;
    StepResult r;
    int decisions = 0;
    do {
      r = env.step(c.command(env.view()).command);
      ++decisions;
    } while (!r.terminated && !r.truncated);
    if (!c.lastPlan().solved || c.stats().plans != plans_at_start) continue;  // replanned: prediction void
    ++checked;
    EXPECT_EQ(outcomeName(r.outcome), std::string(outcomeName(predicted.outcome))) << "room " << room;
    EXPECT_EQ(decisions, predicted.decisions) << "room " << room;
  }
  EXPECT_GE(checked, 3);
  std::cout << checked << " episodes checked, " << replaced << " with a replaced first plan\n";
}

}  // namespace
}  // namespace fb
