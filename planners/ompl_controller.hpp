#pragma once
// The `ompl` leader: a Reeds-Shepp plan at reset, tracked by pure pursuit with cusp handling,
// replanned from the current pose when the leader drifts off the path. With predict_follower it
// predicts its follower: every plan is driven first in a copy of the world (the same delayed PD
// follower, delay and collision rules), and a plan whose prediction ends in a collision is
// replaced by a plan of the next seed, up to predict_attempts plans.
#include <memory>

#include "planners/path_tracker.hpp"
#include "planners/reeds_shepp_planner.hpp"
#include "world/controller.hpp"

namespace fb {

struct OmplSettings {
  PlannerSettings planner;
  TrackerSettings tracker;
  double replan_deviation_m = 0.3;  ///< replan when farther than this from the path
  int max_replans = 3;
  bool predict_follower = false;  ///< check each plan by driving it in a copy of the world
  int predict_attempts = 6;       ///< plans tried per (re)plan when predictions fail
};

/// How a plan fared when driven in the copy of the world.
struct Prediction {
  Outcome outcome = Outcome::kRunning;
  int decisions = 0;
};

class OmplController final : public Controller {
 public:
  explicit OmplController(OmplSettings s);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  void resetInWorld(const FormationEnv& env, uint64_t seed) override;
  ControlOutput command(const LeaderView& view) override;
  ControllerStats stats() const override { return stats_; }
  /// A copy that tracks the current plan (sharing the planner) and neither replans nor predicts:
  /// a shield's prediction continues with it.
  std::unique_ptr<Controller> clone() const override;
  /// A shield's command instead of its own: the copy of the world follows what was executed.
  void executed(const Command& command) override { executed_ = command; }
  const PlanResult& lastPlan() const { return plan_; }
  /// The prediction of the plan in use (outcome kRunning without predict_follower).
  const Prediction& lastPrediction() const { return prediction_; }

 private:
  void start(const Map& map, const Pose2& leader_start, uint64_t seed);
  void planFrom(const Pose2& pose);
  /// One plan from `pose` with the next seed; counts it in the stats.
  PlanResult planOnce(const Pose2& pose);
  /// Drives `plan` from the mirror's state in the prediction world (pure pursuit, no replans),
  /// with the one prediction routine (world/prediction.hpp).
  Prediction predict(const PlanResult& plan);
  OmplSettings s_;
  std::shared_ptr<ReedsSheppPlanner> planner_;
  PathTracker tracker_;
  PlanResult plan_;
  Prediction prediction_;
  /// With predict_follower: the world as this controller's commands drive it (the world is
  /// deterministic, so it stays equal to the real one).
  std::shared_ptr<FormationEnv> mirror_, sim_;  ///< sim_: the world predictions run in (a clone drops both)
  ControllerStats stats_;
  Command executed_;     ///< the last decision's executed command, stepped into mirror_ at the next
  bool pending_ = false; ///< executed_ is still to be stepped into mirror_
  uint64_t seed_ = 0;
  int replans_ = 0;
};

}  // namespace fb
