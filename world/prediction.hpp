#pragma once
// The one prediction routine: drive a prediction world (a FormationEnv with the same settings,
// restored to a saved state) for a horizon with a policy, and say how the pair fared. The
// follower shield (shield/) judges its candidates with it, the follower-predicting planner
// (`ompl:predict=1`) its plans.
#include <algorithm>
#include <vector>

#include "world/formation_env.hpp"

namespace fb {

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
