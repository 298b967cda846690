#include "planners/ompl_controller.hpp"

namespace fb {

OmplController::OmplController(OmplSettings s) : s_(std::move(s)), tracker_(s_.tracker) {
  ReedsSheppPlanner check(Map{}, s_.planner);  // validates the planner name and settings
}

void OmplController::planFrom(const Pose2& pose) {
  plan_ = planner_->plan(pose, static_cast<uint32_t>(seed_ + 7919u * static_cast<uint64_t>(stats_.plans)));
  stats_.planning_time_s += plan_.planning_time_s;
  ++stats_.plans;
  if (plan_.solved) tracker_.setPath(withDirections(plan_.path));
}

void OmplController::reset(const Map& map, const Pose2& start, uint64_t seed) {
  planner_ = std::make_unique<ReedsSheppPlanner>(map, s_.planner);
  stats_ = {};
  seed_ = seed;
  replans_ = 0;
  tracker_ = PathTracker(s_.tracker);
  planFrom(start);
}

ControlOutput OmplController::command(const LeaderView& view) {
  if (plan_.solved && !tracker_.done() && tracker_.deviation(view.pose) > s_.replan_deviation_m &&
      replans_ < s_.max_replans) {
    ++replans_;
    planFrom(view.pose);
  }
  if (!plan_.solved) return {{0.0, 0.0}, ControlStatus::kNoPlan};
  return {tracker_.command(view.pose), ControlStatus::kOk};
}

}  // namespace fb
