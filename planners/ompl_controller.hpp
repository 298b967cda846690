#pragma once
// The `ompl` leader: a Reeds-Shepp plan at reset, tracked by pure pursuit with cusp handling,
// replanned from the current pose when the leader drifts off the path. With predict_follower it
// predicts its follower: every plan is driven first in a prediction world (the nominal follower
// model restarted from what the leader senses, world/prediction.hpp), and a plan whose prediction
// ends in a collision is replaced by a plan of the next seed, up to predict_attempts plans.
#include <memory>

#include "planners/path_tracker.hpp"
#include "planners/reeds_shepp_planner.hpp"
#include "world/controller.hpp"
#include "world/prediction.hpp"

namespace fb {

struct OmplSettings {
  PlannerSettings planner;
  TrackerSettings tracker;
  double replan_deviation_m = 0.3;  ///< replan when farther than this from the path
  int max_replans = 3;
  bool predict_follower = false;  ///< check each plan by driving it in a prediction world
  int predict_attempts = 6;       ///< plans tried per (re)plan when predictions fail
};

/// How a plan fared when driven in the prediction world.
struct Prediction {
  Outcome outcome = Outcome::kRunning;
  int decisions = 0;
};

class OmplController final : public Controller {
 public:
  explicit OmplController(OmplSettings s);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  void start(const EpisodeStart& s) override;
  ControlOutput command(const LeaderView& view) override;
  ControllerStats stats() const override { return stats_; }
  /// A copy that tracks the current plan (sharing the planner) and neither replans nor predicts:
  /// a shield's prediction continues with it.
  std::unique_ptr<Controller> clone() const override;
  const PlanResult& lastPlan() const { return plan_; }
  /// The prediction of the plan in use (outcome kRunning without predict_follower).
  const Prediction& lastPrediction() const { return prediction_; }

 private:
  void begin(const Map& map, const LeaderView* view, const Pose2& leader_start, uint64_t seed);
  /// Plans from `pose`; with predictions, from the view's state (`view` is that decision's).
  void planFrom(const Pose2& pose, const LeaderView* view);
  /// One plan from `pose` with the next seed; counts it in the stats.
  PlanResult planOnce(const Pose2& pose);
  /// Drives `plan` in the prediction world from this decision's state (pure pursuit, no
  /// replans), with the one prediction routine (world/prediction.hpp).
  Prediction predict(const PlanResult& plan);
  OmplSettings s_;
  std::shared_ptr<ReedsSheppPlanner> planner_;
  PathTracker tracker_;
  PlanResult plan_;
  Prediction prediction_;
  /// With predict_follower: where plans are predicted (a clone drops it).
  std::shared_ptr<PredictionWorld> world_;
  ControllerStats stats_;
  uint64_t seed_ = 0;
  int replans_ = 0;
};

}  // namespace fb
