#include "planners/reeds_shepp_planner.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/util/Console.h>

#include "planners/reeds_shepp_distance.hpp"
#include "planners/seeded_kpiece.hpp"
#include "planners/se2_nearest_neighbors.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace fb {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// OMPL's SO(2) range is [-pi, pi).
double so2(double yaw) {
  const double a = wrapAngle(yaw);
  return a >= M_PI ? a - 2.0 * M_PI : a;
}

/// Uniform SE(2) sampling from a generator seeded per plan, so that a plan does not depend on how
/// many OMPL random generators other threads created before it.
class SeededSe2Sampler final : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, const Vec2& lo, const Vec2& hi, uint64_t seed)
      : ob::StateSampler(space), lo_(lo), hi_(hi), rng_(seed) {}
  void sampleUniform(ob::State* s) override {
    auto* st = s->as<ob::SE2StateSpace::StateType>();
    st->setXY(u(lo_.x(), hi_.x()), u(lo_.y(), hi_.y()));
    st->setYaw(u(-M_PI, M_PI));
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double d) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* st = s->as<ob::SE2StateSpace::StateType>();
    st->setXY(std::clamp(n->getX() + u(-d, d), lo_.x(), hi_.x()), std::clamp(n->getY() + u(-d, d), lo_.y(), hi_.y()));
    st->setYaw(so2(n->getYaw() + u(-d, d)));
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double sd) override {
    const auto* m = mean->as<ob::SE2StateSpace::StateType>();
    auto* st = s->as<ob::SE2StateSpace::StateType>();
    std::normal_distribution<double> g(0.0, sd);
    st->setXY(std::clamp(m->getX() + g(rng_), lo_.x(), hi_.x()), std::clamp(m->getY() + g(rng_), lo_.y(), hi_.y()));
    st->setYaw(so2(m->getYaw() + g(rng_)));
  }

 private:
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  Vec2 lo_, hi_;
  std::mt19937_64 rng_;
};

/// The Reeds-Shepp space with the fast distance (planners/reeds_shepp_distance.hpp, or OMPL's
/// with `own` false) and a memory of the distances to the last second argument. RRT* asks for the distance from every
/// neighbour to a new state twice: in the neighbour search and again as the motion's cost (same
/// arguments, same order); the second time is answered from memory, keyed by the states'
/// contents (OMPL reuses scratch states). With `own`, a motion check follows the fast solver's
/// path (reedsSheppPath: the word it found, OMPL's path but where two words tie) instead of
/// OMPL's solution of all 48 words; the interpolation along a path is OMPL's arithmetic.
class FastReedsShepp final : public ob::ReedsSheppStateSpace {
 public:
  FastReedsShepp(double rho, bool own) : ob::ReedsSheppStateSpace(rho), own_(own) {}
  double distance(const ob::State* a, const ob::State* b) const override {
    const double yaw = a->as<ob::SE2StateSpace::StateType>()->getYaw();
    return distanceBelow(a, b, std::numeric_limits<double>::infinity(), std::cos(yaw), std::sin(yaw));
  }
  /// The distance when it is below `below`, else infinity; cos_a and sin_a are of a's heading.
  double distanceBelow(const ob::State* a, const ob::State* b, double below, double cos_a, double sin_a) const {
    const Key ka = key(a), kb = key(b);
    if (kb != to_) {
      to_ = kb;
      from_.clear();
    }
    const auto it = from_.find(a);
    double d;
    if (it != from_.end() && it->second.first == ka) {
      d = it->second.second;
    } else {
      d = own_ ? reedsSheppDistance({ka[0], ka[1], ka[2], cos_a, sin_a}, kb[0], kb[1], kb[2], rho_, below)
               : ob::ReedsSheppStateSpace::distance(a, b);
      if (d < below) from_[a] = {ka, d};  // only exact distances are remembered
    }
    return d < below ? d : std::numeric_limits<double>::infinity();
  }
  double turningRadius() const { return rho_; }
  using ob::ReedsSheppStateSpace::interpolate;
  /// As OMPL's, but with the fast solver's path (own_) instead of OMPL's solution of all 48 words,
  /// which was half of a motion check's time: the motion validator calls this with firstTime
  /// set once per motion, and every interpolated state of the motion follows that path.
  void interpolate(const ob::State* from, const ob::State* to, double t, bool& firstTime, ReedsSheppPath& path,
                   ob::State* state) const override {
    if (!own_) return ob::ReedsSheppStateSpace::interpolate(from, to, t, firstTime, path, state);
    if (firstTime) {
      if (t >= 1.0 || t <= 0.0) {  // an end of the motion: no path needed
        if (state != (t >= 1.0 ? to : from)) copyState(state, t >= 1.0 ? to : from);
        return;
      }
      path = fastPath(from, to);
      firstTime = false;
    }
    interpolate(from, path, t, state);
  }
  /// OMPL's interpolation along a path, step for step the same arithmetic, without the scratch
  /// state it allocates and frees per call (a motion check interpolates every 0.05 m).
  void interpolate(const ob::State* from, const ReedsSheppPath& path, double t, ob::State* state) const override {
    const auto* f = from->as<StateType>();
    double x = 0.0, y = 0.0, yaw = f->getYaw();
    double seg = t * path.length(), phi, v;
    for (unsigned i = 0; i < 5 && seg > 0; ++i) {
      if (path.length_[i] < 0) {
        v = std::max(-seg, path.length_[i]);
        seg += v;
      } else {
        v = std::min(seg, path.length_[i]);
        seg -= v;
      }
      phi = yaw;
      switch (path.type_[i]) {
        case RS_LEFT:
          x = x + std::sin(phi + v) - std::sin(phi), y = y - std::cos(phi + v) + std::cos(phi), yaw = phi + v;
          break;
        case RS_RIGHT:
          x = x - std::sin(phi - v) + std::sin(phi), y = y + std::cos(phi - v) - std::cos(phi), yaw = phi - v;
          break;
        case RS_STRAIGHT:
          x = x + v * std::cos(phi), y = y + v * std::sin(phi);
          break;
        case RS_NOP:
          break;
      }
    }
    auto* out = state->as<StateType>();
    out->setX(x * rho_ + f->getX());
    out->setY(y * rho_ + f->getY());
    out->setYaw(yaw);
    getSubspace(1)->enforceBounds(out->as<ob::SO2StateSpace::StateType>(1));
  }

 private:
  using Key = std::array<double, 3>;
  static Key key(const ob::State* s) {
    const auto* q = s->as<ob::SE2StateSpace::StateType>();
    return {q->getX(), q->getY(), q->getYaw()};
  }
  /// The fast solver's shortest path from a to b as OMPL's path type (OMPL's when none is found).
  ReedsSheppPath fastPath(const ob::State* a, const ob::State* b) const {
    const auto *p = a->as<StateType>(), *q = b->as<StateType>();
    const double dx = q->getX() - p->getX(), dy = q->getY() - p->getY();
    const double c = std::cos(p->getYaw()), s = std::sin(p->getYaw());
    const ReedsSheppSegments seg =
        reedsSheppPath((c * dx + s * dy) / rho_, (-s * dx + c * dy) / rho_, q->getYaw() - p->getYaw());
    const ReedsSheppPathSegmentType* type = omplType(seg);
    if (!type) return reedsShepp(a, b);
    const auto& l = seg.length;
    return ReedsSheppPath(type, l[0], l[1], seg.count > 2 ? l[2] : 0.0, seg.count > 3 ? l[3] : 0.0,
                          seg.count > 4 ? l[4] : 0.0);
  }
  /// The row of OMPL's table of path types with the segments' kinds; null when none has them.
  static const ReedsSheppPathSegmentType* omplType(const ReedsSheppSegments& seg) {
    using Kind = ReedsSheppSegments::Kind;
    for (const auto& row : reedsSheppPathType) {
      bool same = seg.count > 0;
      for (int i = 0; i < 5 && same; ++i) {
        const ReedsSheppPathSegmentType want =
            i >= seg.count ? RS_NOP
                           : seg.kind[static_cast<size_t>(i)] == Kind::kLeft ? RS_LEFT
                           : seg.kind[static_cast<size_t>(i)] == Kind::kRight ? RS_RIGHT : RS_STRAIGHT;
        same = row[i] == want;
      }
      if (same) return row;
    }
    return nullptr;
  }
  bool own_;
  mutable Key to_{NAN, NAN, NAN};
  mutable std::unordered_map<const ob::State*, std::pair<Key, double>> from_;
};

/// OMPL planners keep their own generator in a protected member; this seeds it. Planners without
/// one draw only from the seeded state sampler (PLAIN below); the KPIECE family also has a
/// generator in each grid (planners/seeded_kpiece.hpp). Left out because no seed makes them
/// repeatable: PRM and PRM* grow their roadmap in a second thread that races the solution check;
/// BIT*, ABIT*, AIT*, Informed RRT* and SORRT* sample through informed samplers with generators
/// of their own; STRIDE picks the motion to extend from a GNAT tree whose pivots an unseeded
/// generator chooses (tests/test_eval.cpp, EveryListedPlannerIsRepeatable; tests/test_controllers.cpp,
/// the plans-twice tests).
template <class P>
class Seeded : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, uint32_t seed) : P(si) { this->rng_.setLocalSeed(seed); }
};

/// The bounded neighbour search over a planner's motions in the fast space.
template <class Motion>
std::shared_ptr<ompl::NearestNeighbors<Motion*>> boundedSearch(const FastReedsShepp& space) {
  return std::make_shared<Se2BoundedNearestNeighbors<Motion*>>(
      space.turningRadius(),
      [&space](Motion* const& a, Motion* const& b, double below, double cos_a, double sin_a) {
        return space.distanceBelow(a->state, b->state, below, cos_a, sin_a);
      });
}

/// A seeded tree planner whose neighbour search bounds the Reeds-Shepp distance from below.
template <class P>
class SeededBounded : public Seeded<P> {
 public:
  SeededBounded(const ob::SpaceInformationPtr& si, uint32_t seed, const FastReedsShepp& space) : Seeded<P>(si, seed) {
    this->nn_ = boundedSearch<typename P::Motion>(space);
  }
};

/// RRT* with k nearest neighbours connects a new state to a neighbour, as parent or by rewiring,
/// only when their distance is below the planner's range, or when the neighbour is the state it
/// was steered from (at most the range away, to rounding): its neighbour search leaves out what
/// is farther (Se2BoundedNearestNeighbors::setNearestKRadius, with a margin for that rounding).
/// The neighbours it drops would each have been skipped, so the plan is the same.
class SeededBoundedRRTstar : public SeededBounded<og::RRTstar> {
 public:
  using SeededBounded<og::RRTstar>::SeededBounded;
  void setup() override {
    SeededBounded<og::RRTstar>::setup();
    auto* nn = dynamic_cast<Se2BoundedNearestNeighbors<Motion*>*>(nn_.get());
    if (nn) nn->setNearestKRadius(getKNearest() ? getRange() * (1.0 + 1e-6) : std::numeric_limits<double>::infinity());
  }
};

class SeededRRTConnect : public Seeded<og::RRTConnect> {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, uint32_t seed, const FastReedsShepp& space)
      : Seeded<og::RRTConnect>(si, seed) {
    tStart_ = boundedSearch<Motion>(space);
    tGoal_ = boundedSearch<Motion>(space);
  }
};

/// The KPIECE family: Seeded, and their grids' generators too.
using SeededKpiece1 = kpiece::WithSeededGrid<Seeded<og::KPIECE1>>;
using SeededBkpiece1 = kpiece::WithSeededGrids<Seeded<og::BKPIECE1>, kpiece::Bkpiece1Rng>;
using SeededLbkpiece1 = kpiece::WithSeededGrids<Seeded<og::LBKPIECE1>, kpiece::Lbkpiece1Rng>;

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

/// Allocates a planner from the space and the seed; planners that can use the bounded neighbour
/// search get it when the space is the fast one.
using Alloc = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, uint32_t)>;

const std::map<std::string, Alloc>& planners() {
#define SEEDED(NAME, CLASS) {NAME, [](const ob::SpaceInformationPtr& si, uint32_t s) { return std::make_shared<Seeded<CLASS>>(si, s); }}
#define SEEDS_ITSELF(NAME, CLASS) {NAME, [](const ob::SpaceInformationPtr& si, uint32_t s) { return std::make_shared<CLASS>(si, s); }}
#define PLAIN(NAME, CLASS) {NAME, [](const ob::SpaceInformationPtr& si, uint32_t) { return std::make_shared<CLASS>(si); }}
#define BOUNDED(NAME, CLASS, BOUNDED_CLASS)                                                      \
  {NAME, [](const ob::SpaceInformationPtr& si, uint32_t s) -> ob::PlannerPtr {                   \
     if (const auto* fast = dynamic_cast<const FastReedsShepp*>(si->getStateSpace().get()))      \
       return std::make_shared<BOUNDED_CLASS>(si, s, *fast);                                     \
     return std::make_shared<Seeded<CLASS>>(si, s);                                              \
   }}
  static const std::map<std::string, Alloc> m{
      BOUNDED("RRTstar", og::RRTstar, SeededBoundedRRTstar), BOUNDED("RRT", og::RRT, SeededBounded<og::RRT>),
      BOUNDED("RRTConnect", og::RRTConnect, SeededRRTConnect),
      SEEDS_ITSELF("LBKPIECE1", SeededLbkpiece1), SEEDS_ITSELF("KPIECE1", SeededKpiece1),
      SEEDS_ITSELF("BKPIECE1", SeededBkpiece1), SEEDED("EST", og::EST), SEEDED("BiEST", og::BiEST),
      SEEDED("SBL", og::SBL), SEEDED("SST", og::SST), SEEDED("TRRT", og::TRRT),
      SEEDED("LBTRRT", og::LBTRRT), SEEDED("PDST", og::PDST),
      SEEDED("RRTXstatic", og::RRTXstatic), PLAIN("LazyPRM", og::LazyPRM), PLAIN("LazyPRMstar", og::LazyPRMstar),
      SEEDED("RRTsharp", og::RRTsharp), PLAIN("BiTRRT", og::BiTRRT), PLAIN("FMT", og::FMT),
      PLAIN("BFMT", og::BFMT),
  };
#undef SEEDED
#undef SEEDS_ITSELF
#undef PLAIN
#undef BOUNDED
  return m;
}

}  // namespace

std::vector<std::string> omplPlannerNames() {
  std::vector<std::string> names;
  for (const auto& [k, v] : planners()) names.push_back(k);
  return names;
}

ReedsSheppPlanner::ReedsSheppPlanner(const Map& map, PlannerSettings s) : map_(map), s_(std::move(s)) {
  if (!planners().count(s_.planner)) {
    std::string known;
    for (const auto& n : omplPlannerNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown OMPL planner '" + s_.planner + "' (known: " + known + ")");
  }
  for (double v : {s_.time_s, s_.turning_radius_m, s_.robot_radius_m, s_.resolution_m})
    if (!std::isfinite(v) || v <= 0) throw std::invalid_argument("ompl: time, turning radius, radius and resolution must be positive");
  for (double v : {s_.margin_m, s_.follower_offset_m, s_.follower_clearance_m, s_.follower_exempt_m})
    if (!std::isfinite(v) || v < 0) throw std::invalid_argument("ompl: margins and follower distances must be non-negative");
  if (s_.ptc_checks < 1) throw std::invalid_argument("ompl: checks must be at least 1");
  if (s_.rs_solver != "fast" && s_.rs_solver != "exact" && s_.rs_solver != "ompl")
    throw std::invalid_argument("ompl: rs_solver must be fast, exact or ompl, not '" + s_.rs_solver + "'");
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  world_ = makeCollisionWorld(s_.backend, map_.obstacles);
}

ReedsSheppPlanner::~ReedsSheppPlanner() = default;

Pose2 ReedsSheppPlanner::goalPose() const {
  const Vec2 g = map_.goal.position;
  Vec2 from = map_.gates.empty() ? g - Vec2(1.0, 0.0) : map_.gates.back().midpoint();
  if ((g - from).norm() < 1e-6) from = g - Vec2(1.0, 0.0);
  const Vec2 d = g - from;
  return {g.x(), g.y(), std::atan2(d.y(), d.x())};
}

bool ReedsSheppPlanner::isValid(const Pose2& q, const Vec2& start) const {
  const double r = s_.robot_radius_m + s_.margin_m;
  auto inBounds = [&](const Vec2& p, double rad) {
    return p.x() - rad >= map_.bounds_min.x() && p.x() + rad <= map_.bounds_max.x() &&
           p.y() - rad >= map_.bounds_min.y() && p.y() + rad <= map_.bounds_max.y();
  };
  const Vec2 p = q.position();
  if (!inBounds(p, s_.robot_radius_m)) return false;
  if (world_->clearance({p, r}, 0.01) < 0.0) return false;
  if (s_.follower_aware && (p - start).norm() > s_.follower_exempt_m) {
    const Vec2 f = virtualTarget(q, s_.follower_offset_m);
    if (!inBounds(f, s_.robot_radius_m)) return false;
    if (world_->clearance({f, 0.0}, s_.follower_clearance_m + 0.01) < s_.follower_clearance_m) return false;
  }
  return true;
}

namespace {

/// SE(2) over the map's bounds with the Reeds-Shepp curves of `s.rs_solver`; the samplers it
/// makes draw from `seed`, `seed + 1`, ... in the order the planner asks for them.
ob::StateSpacePtr rsSpace(const PlannerSettings& s, const Map& map, uint32_t seed) {
  std::shared_ptr<ob::ReedsSheppStateSpace> space;
  if (s.rs_solver == "ompl")
    space = std::make_shared<ob::ReedsSheppStateSpace>(s.turning_radius_m);
  else
    space = std::make_shared<FastReedsShepp>(s.turning_radius_m, s.rs_solver == "fast");
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.bounds_min.x());
  bounds.setLow(1, map.bounds_min.y());
  bounds.setHigh(0, map.bounds_max.x());
  bounds.setHigh(1, map.bounds_max.y());
  space->setBounds(bounds);
  const Vec2 lo = map.bounds_min, hi = map.bounds_max;
  auto next_seed = std::make_shared<uint64_t>(seed);
  space->setStateSamplerAllocator([lo, hi, next_seed](const ob::StateSpace* sp) {
    return std::make_shared<SeededSe2Sampler>(sp, lo, hi, (*next_seed)++);
  });
  return space;
}

/// From `start` to `goal` (within 0.1 in OMPL's SE(2) distance), minimising path length.
ob::ProblemDefinitionPtr rsProblem(const ob::SpaceInformationPtr& si, const Pose2& start, const Pose2& goal) {
  ob::ScopedState<ob::SE2StateSpace> from(si->getStateSpace()), to(si->getStateSpace());
  from->setXY(start.x, start.y);
  from->setYaw(so2(start.theta));
  to->setXY(goal.x, goal.y);
  to->setYaw(so2(goal.theta));
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(from, to, 0.1);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  return pdef;
}

/// The solution of `pdef` into `r`: simplified (seeded, until `stop_simplifying`) when
/// `s.simplify`, its length, and its states interpolated about `s.path_spacing_m` apart.
void readSolution(const ob::SpaceInformationPtr& si, const ob::ProblemDefinition& pdef, const PlannerSettings& s,
                  uint32_t seed, const std::function<bool()>& stop_simplifying, PlanResult& r) {
  og::PathGeometric path(*pdef.getSolutionPath()->as<og::PathGeometric>());
  if (s.simplify) {
    SeededSimplifier simplifier(si, seed ^ 0x5eedu);
    simplifier.simplify(path, ob::PlannerTerminationCondition(stop_simplifying));
  }
  r.length_m = path.length();
  path.interpolate(std::max<unsigned>(2, static_cast<unsigned>(std::ceil(path.length() / s.path_spacing_m))));
  for (const ob::State* st : path.getStates()) {
    const auto* q = st->as<ob::SE2StateSpace::StateType>();
    r.path.push_back({q->getX(), q->getY(), q->getYaw()});
  }
}

}  // namespace

PlanResult ReedsSheppPlanner::plan(const Pose2& start, uint32_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const ob::StateSpacePtr space = rsSpace(s_, map_, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const Vec2 start_p = start.position();
  si->setStateValidityChecker([this, start_p](const ob::State* s) {
    const auto* st = s->as<ob::SE2StateSpace::StateType>();
    return isValid({st->getX(), st->getY(), st->getYaw()}, start_p);
  });
  si->setStateValidityCheckingResolution(s_.resolution_m / space->getMaximumExtent());
  if (s_.rs_solver != "ompl") si->setMotionValidator(std::make_shared<ob::ReedsSheppMotionValidator>(si));
  si->setup();
  const ob::ProblemDefinitionPtr pdef = rsProblem(si, start, goalPose());

  ob::PlannerPtr planner = planners().at(s_.planner)(si, seed);
  planner->setProblemDefinition(pdef);
  planner->setup();
  int64_t count = 0;
  const double cap = s_.time_s;
  ob::PlannerTerminationCondition ptc([&] { return ++count > s_.ptc_checks || elapsed() > cap; });
  const ob::PlannerStatus st = planner->solve(ptc);

  PlanResult r;
  r.status = st.asString();
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  int64_t k = 0;
  if (r.solved) readSolution(si, *pdef, s_, seed, [&] { return ++k > 200 || elapsed() > 2 * cap; }, r);
  r.planning_time_s = elapsed();
  return r;
}

bool kpieceGridSeedingHolds() {
  // Where the member the header names lies in a grid, found without constructing one (building
  // and destroying OMPL's grids in an instrumented translation unit breaks them under ASan):
  // OMPL 1.5 declares the generator last, so it must end the object, up to padding.
  using Grid = kpiece::Open<og::KPIECE1>::Grid;
  alignas(Grid) unsigned char storage[sizeof(Grid)];
  const Grid* g = reinterpret_cast<const Grid*>(storage);
  const auto member = get(kpiece::Kpiece1Rng{});
  const auto offset = reinterpret_cast<const unsigned char*>(&(g->*member)) - storage;
  const auto end = static_cast<std::ptrdiff_t>(offset + sizeof(ompl::RNG));
  return offset > 0 && end <= static_cast<std::ptrdiff_t>(sizeof(Grid)) &&
         static_cast<std::ptrdiff_t>(sizeof(Grid)) - end < static_cast<std::ptrdiff_t>(alignof(Grid));
}

}  // namespace fb
