#pragma once
// The `ompl` leader: a Reeds-Shepp plan at reset, tracked by pure pursuit with cusp handling,
// replanned from the current pose when the leader drifts off the path.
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
};

class OmplController final : public Controller {
 public:
  explicit OmplController(OmplSettings s);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  ControlOutput command(const LeaderView& view) override;
  ControllerStats stats() const override { return stats_; }
  const PlanResult& lastPlan() const { return plan_; }

 private:
  void planFrom(const Pose2& pose);
  OmplSettings s_;
  std::unique_ptr<ReedsSheppPlanner> planner_;
  PathTracker tracker_;
  PlanResult plan_;
  ControllerStats stats_;
  uint64_t seed_ = 0;
  int replans_ = 0;
};

}  // namespace fb
