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
  const PairPrediction p = predictPair(  // the plan driven to the episode's end, no replans
      *sim_, mirror_->map(), mirror_->saveState(), 0, 0.0, [&](int) { return tracker.command(sim_->leader()); });
  return {p.end.outcome, p.decisions};
}

void OmplController::planFrom(const Pose2& pose) {
  if (!mirror_) {
    plan_ = planOnce(pose);
    prediction_ = {};
  } else {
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
  c->mirror_.reset();
  c->sim_.reset();
  c->replans_ = s_.max_replans;  // a prediction tracks the plan it has
  return c;
}

void OmplController::start(const Map& map, const Pose2& leader_start, uint64_t seed) {
  planner_ = std::make_shared<ReedsSheppPlanner>(map, s_.planner);
  stats_ = {};
  seed_ = seed;
  replans_ = 0;
  pending_ = false;
  tracker_ = PathTracker(s_.tracker);
  planFrom(leader_start);
}

void OmplController::reset(const Map& map, const Pose2& leader_start, uint64_t seed) {
  mirror_.reset();  // no world to copy: plans are not predicted
  start(map, leader_start, seed);
}

void OmplController::resetInWorld(const FormationEnv& env, uint64_t seed) {
  mirror_.reset();
  if (s_.predict_follower) mirror_ = env.copy(), sim_ = env.copy();
  start(env.map(), env.leader(), seed);
}

ControlOutput OmplController::command(const LeaderView& view) {
  // The copy of the world catches up with the last decision's command, as executed.
  if (pending_ && mirror_ && mirror_->outcome() == Outcome::kRunning) mirror_->step(executed_);
  pending_ = false;
  if (plan_.solved && !tracker_.done() && tracker_.deviation(view.pose) > s_.replan_deviation_m &&
      replans_ < s_.max_replans) {
    ++replans_;
    planFrom(view.pose);
  }
  const ControlOutput out = plan_.solved ? ControlOutput{tracker_.command(view.pose), ControlStatus::kOk}
                                         : ControlOutput{{0.0, 0.0}, ControlStatus::kNoPlan};
  executed_ = out.command;
  pending_ = true;
  return out;
}

}  // namespace fb
