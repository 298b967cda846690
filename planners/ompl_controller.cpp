#include "planners/ompl_controller.hpp"

#include <stdexcept>

#include "world/prediction.hpp"

namespace fb {

OmplController::OmplController(OmplSettings s) : s_(std::move(s)), tracker_(s_.tracker) {
  ReedsSheppPlanner check(Map{}, s_.planner);  // validates the planner name and settings
  if (s_.predict_attempts < 1) throw std::invalid_argument("ompl: predict_attempts must be at least 1");
}

PlanResult OmplController::planOnce(const Pose2& pose) {
  PlanResult r = planner_->plan(pose, static_cast<uint32_t>(seed_ + 7919u * static_cast<uint64_t>(stats_.plans)));
  stats_.planning_time_s += r.planning_time_s;
  ++stats_.plans;
  return r;
}

Prediction OmplController::predict(const PlanResult& plan) {
  PathTracker tracker(s_.tracker);
  tracker.setPath(withDirections(plan.path));
  FormationEnv& sim = world_->sim();
  const PairPrediction p = predictPair(  // the plan driven to the episode's end, no replans
      sim, world_->map(), world_->from(), 0, 0.0, [&](int) { return tracker.command(sim.leader()); });
  return {p.end.outcome, p.decisions};
}

void OmplController::planFrom(const Pose2& pose, const LeaderView* view) {
  if (!world_ || !view) {
    plan_ = planOnce(pose);
    prediction_ = {};
  } else {
    world_->restart(*view);
    // The first plan predicted to succeed; failing that, the one that lasted longest.
    PlanResult best;
    Prediction best_p;
    for (int k = 0; k < s_.predict_attempts; ++k) {
      PlanResult r = planOnce(pose);
      if (!r.solved) continue;
      const Prediction p = predict(r);
      if (!best.solved || p.outcome == Outcome::kSuccess || p.decisions > best_p.decisions) {
        best = std::move(r);
        best_p = p;
      }
      if (p.outcome == Outcome::kSuccess) break;
    }
    plan_ = std::move(best);
    prediction_ = best_p;
  }
  if (plan_.solved) tracker_.setPath(withDirections(plan_.path));
}

std::unique_ptr<Controller> OmplController::clone() const {
  auto c = std::make_unique<OmplController>(*this);
  c->world_.reset();
  c->replans_ = s_.max_replans;  // a prediction tracks the plan it has
  return c;
}

void OmplController::begin(const Map& map, const LeaderView* view, const Pose2& leader_start, uint64_t seed) {
  planner_ = std::make_shared<ReedsSheppPlanner>(map, s_.planner);
  stats_ = {};
  seed_ = seed;
  replans_ = 0;
  tracker_ = PathTracker(s_.tracker);
  planFrom(leader_start, view);
}

void OmplController::reset(const Map& map, const Pose2& leader_start, uint64_t seed) {
  world_.reset();  // no follower model: plans are not predicted
  begin(map, nullptr, leader_start, seed);
}

void OmplController::start(const EpisodeStart& st) {
  world_.reset();
  if (s_.predict_follower) world_ = std::make_shared<PredictionWorld>(st.model, st.view);
  begin(*st.view.map, &st.view, st.view.pose, st.seed);
}

ControlOutput OmplController::command(const LeaderView& view) {
  if (plan_.solved && !tracker_.done() && tracker_.deviation(view.pose) > s_.replan_deviation_m &&
      replans_ < s_.max_replans) {
    ++replans_;
    planFrom(view.pose, &view);
  }
  const ControlOutput out = plan_.solved ? ControlOutput{tracker_.command(view.pose), ControlStatus::kOk}
                                         : ControlOutput{{0.0, 0.0}, ControlStatus::kNoPlan};
  return out;
}

}  // namespace fb
