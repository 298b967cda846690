#pragma once
// The one prediction routine: drive a prediction world (a FormationEnv of the nominal follower
// model, restarted from what the leader senses) for a horizon with a policy, and say how the pair
// fared. The follower shield (shield/) judges its candidates with it, the follower-predicting
// planner (`ompl:predict=1`) its plans. Predictions never see the true world (SPEC section 10).
#include <algorithm>
#include <deque>
#include <vector>

#include "world/controller.hpp"
#include "world/formation_env.hpp"

namespace fb {

/// A leader's prediction world: the nominal model on the episode's map, restarted at each
/// decision from the leader's view (its pose and past poses, the perceived follower pose).
class PredictionWorld {
 public:
  PredictionWorld(const NominalModel& model, const LeaderView& first) : map_(*first.map), sim_(model.settings()) {
    sim_.reset(map_, first.pose, first.follower);  // the map and, under path guidance, the guide from the start
    restart(first);
  }
  /// Restarts the world from `now`; returns the state every prediction of this decision starts
  /// from. `delay` >= 0: the follower's delay to assume from now on (an estimate), else the model's.
  const std::vector<double>& restart(const LeaderView& now, int delay = -1) {
    if (delay >= 0) sim_.setFollowerDelay(delay);
    sim_.restartFrom(now, last_decision_ + 1 == now.decision ? &last_follower_ : nullptr);
    from_ = sim_.saveState();
    last_decision_ = now.decision, last_follower_ = now.follower;  // what the next restart compares with
    return from_;
  }
  const std::vector<double>& from() const { return from_; }
  FormationEnv& sim() { return sim_; }
  const Map& map() const { return map_; }

 private:
  Map map_;
  FormationEnv sim_;
  std::vector<double> from_;
  int last_decision_ = -2;  ///< the last restart's decision (none yet: no decision follows it)
  Pose2 last_follower_;     ///< and the follower perceived then
};

/// An online estimate of the follower's delay from what the leader perceives (SPEC section 10's
/// estimator): every decision, for each delay in [0, max_delay], the nominal PD law replays the
/// last `window` decisions from the follower pose perceived then, fed the leader's own trail, and
/// its miss against the pose perceived now enters that delay's running mean square (weight
/// `rate`). The estimate is the nominal until `window` + 5 decisions, then the delay of the least,
/// changed only when another's is kSwitch smaller.
class DelayEstimator {
 public:
  DelayEstimator(const EnvSettings& model, int max_delay = 8, int window = 8, double rate = 0.03);
  static constexpr double kSwitch = 0.1;  ///< a delay replaces the estimate when its score is this much smaller
  void observe(const LeaderView& view);
  int delay() const { return estimate_; }

 private:
  FollowerSettings nominal_;
  double dt_;
  int substeps_, window_;
  double rate_;
  std::deque<Pose2> seen_;     ///< the perceived follower, the last window + 1 decisions
  std::vector<double> score_;  ///< running mean square miss per delay
  int observed_ = 0, estimate_;
};

/// How a prediction went.
struct PairPrediction {
  int decisions = 0;        ///< decisions driven
  StepResult end;           ///< the step that ended the episode; outcome kRunning when the horizon did
  int below_margin = -1;    ///< the first decision after which a robot's rim clearance was under the
                            ///< margin (-1: none), among the steps that did not end the episode
  double follower_clear_m = 0.0, leader_clear_m = 0.0;  ///< least rim clearances before the end
  bool ended() const { return end.terminated || end.truncated; }
};

/// Restores `sim` to `from` on `map` and drives it up to `horizon` decisions (horizon < 1: until
/// the episode ends). `command(d)` gives decision d's command.
template <class CommandFn>
PairPrediction predictPair(FormationEnv& sim, const Map& map, const std::vector<double>& from, int horizon,
                           double margin_m, CommandFn command) {
  sim.restoreState(map, from);
  PairPrediction p;
  p.follower_clear_m = sim.followerClearance();
  p.leader_clear_m = sim.leaderClearance();
  for (int d = 0; horizon < 1 || d < horizon; ++d) {
    const StepResult r = sim.step(command(d));
    ++p.decisions;
    if (r.terminated || r.truncated) {
      p.end = r;
      return p;
    }
    p.follower_clear_m = std::min(p.follower_clear_m, sim.followerClearance());
    p.leader_clear_m = std::min(p.leader_clear_m, sim.leaderClearance());
    if (p.below_margin < 0 && std::min(sim.leaderClearance(), sim.followerClearance()) < margin_m) p.below_margin = d;
  }
  return p;
}

}  // namespace fb
