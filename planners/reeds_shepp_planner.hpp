#pragma once
// Reeds-Shepp planning with OMPL (Reeds & Shepp 1990; Sucan et al. 2012): a plan from the
// leader's start to the goal in SE(2) with a minimum turning radius, forward and reverse motion,
// over a validity checker that asks the CollisionWorld for the robot's clearance. Optionally
// follower-aware: the follower's virtual target (0.90 m behind the leader) must keep its own
// clearance too, so the plan leaves room for the follower's wider path.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "world/map.hpp"
#include "world/robots.hpp"

namespace fb {

struct PlannerSettings {
  std::string planner = "RRTstar";   ///< any name of omplPlannerNames()
  double time_s = 60.0;              ///< wall-clock safety cap on one planning call
  /// The deterministic budget of one plan: how many times the planner may evaluate its
  /// termination condition. OMPL planners evaluate it once per pass of their main loop (RRT*,
  /// RRT, PRM: once per sample) and some also inside inner loops (BIT*-like batches, FMT*'s
  /// expansion), so it equals the iteration count only for the simple tree planners. It binds
  /// long before time_s, so plans do not depend on the machine's load.
  int64_t ptc_checks = 1000;
  double turning_radius_m = 0.5;
  double robot_radius_m = 0.15;
  double margin_m = 0.05;            ///< extra clearance the leader's disc must keep
  bool follower_aware = false;
  double follower_offset_m = 0.90;   ///< distance of the follower's virtual target behind the leader
  double follower_clearance_m = 0.25;  ///< centre clearance the virtual target must keep
  double follower_exempt_m = 1.0;    ///< near the start (where the follower starts) the check is off
  bool simplify = true;              ///< OMPL path simplification (shortcutting, smoothing)
  double resolution_m = 0.05;        ///< motion-validation step (below the wall thickness plus the disc)
  /// How Reeds-Shepp distances are found, fastest first. All three give valid plans of the
  /// same algorithm; "exact" and "ompl" give the same plans bit for bit, "fast" the same up to
  /// ties that rounding breaks differently (RRT* meets many: steered states lie on the paths).
  /// - "ompl": OMPL's defaults: GNAT neighbour search, OMPL's distance, and a Reeds-Shepp
  ///   solution for every state a motion check visits (the path before this setting existed).
  /// - "exact": RRT, RRT* and RRTConnect find neighbours with a lower-bounded exact search
  ///   (planners/se2_nearest_neighbors.hpp; RRT*'s stops at the planner's range, beyond which
  ///   RRT* connects nothing), the distance from each neighbour to a new state is
  ///   solved once for the search and the motion's cost, and a motion's path once for all of its
  ///   checked states (OMPL's ReedsSheppMotionValidator).
  /// - "fast": "exact" with the distance of planners/reeds_shepp_distance.hpp (equal to OMPL's
  ///   to rounding), which skips path words that cannot be the shortest.
  std::string rs_solver = "fast";
  double path_spacing_m = 0.02;      ///< spacing of the poses handed to the tracker
  std::string backend = "fcl";       ///< collision backend of the validity checker
};

struct PlanResult {
  bool solved = false;      ///< an exact path to the goal was found
  std::vector<Pose2> path;  ///< dense poses, start to goal
  double length_m = 0.0;
  double planning_time_s = 0.0;
  std::string status;       ///< OMPL's PlannerStatus as text
};

/// The OMPL geometric planners that can be chosen by name.
std::vector<std::string> omplPlannerNames();

class ReedsSheppPlanner {
 public:
  /// Throws std::invalid_argument for an unknown planner or bad settings.
  ReedsSheppPlanner(const Map& map, PlannerSettings s);
  ~ReedsSheppPlanner();
  /// Plans from `start` to the map's goal; `seed` fixes every random draw of the planner.
  PlanResult plan(const Pose2& start, uint32_t seed);
  /// Whether a leader pose passes the validity checker (for tests).
  bool isValid(const Pose2& pose, const Vec2& start) const;
  /// The goal pose: the goal position, heading from the last gate's midpoint toward it.
  Pose2 goalPose() const;

 private:
  Map map_;
  PlannerSettings s_;
  std::unique_ptr<CollisionWorld> world_;
};

/// Whether planners/seeded_kpiece.hpp reaches the grid's own generator in this OMPL's layout: the
/// member it seeds is an ompl::RNG that ends a KPIECE grid, where OMPL 1.5 declares it (that the
/// seeding takes effect is ReedsShepp.KpieceGridsDrawTheSameInEveryPlan's test). It lives beside
/// the planners because OMPL's grid templates must not be built in a second translation unit
/// (the tests' one broke them under ASan).
bool kpieceGridSeedingHolds();

}  // namespace fb
