#pragma once
// The follower shield, a layer any leader can wear (SPEC section 10): before each decision it
// drives candidate commands in a prediction world (the nominal follower model restarted from what
// the leader senses: the one prediction routine of world/prediction.hpp), and takes the first
// after which neither robot collides within the horizon. The candidates come from the wrapped leader: its own command
// first, then its alternatives (the DQN's actions in order of Q), or, for a leader without
// alternatives, the action table ordered by closeness to its command. A candidate is held for
// `hold` decisions, then the wrapped leader's own policy continues the prediction (on a copy of
// it). Off (`on` false), the wrapper passes the leader's commands through.
#include <memory>
#include <optional>
#include <vector>

#include "shield/stall_recovery.hpp"
#include "world/action_table.hpp"
#include "world/controller.hpp"
#include "world/prediction.hpp"

namespace fb {

/// The shield's settings. With a margin, a candidate that lasts while both robots keep that rim
/// clearance comes first, then one that only avoids collisions. With a berth window (berth_rank),
/// the first candidates are compared by the follower's predicted clearance. The defaults were
/// tuned on suite-family rooms outside data/maps/suite.
struct ShieldSettings {
  bool on = false;
  int horizon = 15;     ///< decisions predicted per candidate (3 s)
  int candidates = 40;  ///< candidates tried, in the wrapped leader's order
  int hold = 5;         ///< decisions each candidate is held (1 s) before the leader's own policy
  double margin_m = 0.0;      ///< rim clearance a prediction keeps to be preferred [m]
  double margin_lag_m = 0.0;  ///< > 0: a candidate that keeps the margin (or the berth window's
                              ///< wider one) is preferred only while its prediction ends no more
                              ///< than this behind the first collision-free candidate's along the
                              ///< map's reference path [m]
  double wait_m = 0.0;  ///< > 0: while the pair is more than d_des + wait_m apart, candidates
                        ///< faster than "slow" come after the others (a leader that waits)
  double wait_speed_mps = 0.0;  ///< with a wait, "slow" is no faster than this; 0: the
                                ///< follower's speed limit
  int berth_rank = 0;   ///< > 0: among the first berth_rank candidates that last the horizon (and
                        ///< keep the margin), the one whose follower keeps the widest predicted
                        ///< rim clearance (counted up to `berth_m`), the earlier on a tie
  double berth_m = 0.3;  ///< with berth_rank: the clearance beyond which candidates are not told apart [m]
  bool berth_pair = false;  ///< with berth_rank: the berth is the least rim clearance of both robots
  double hurry = 0.0;  ///< > 0: once this fraction of the episode's time limit has passed, the
                      ///< wait and the berth window are off (the leader makes for the goal)
  bool pace = false;  ///< with a wait: slow the chosen command along its own arc (v and w scaled
                      ///< down to "slow") instead of trying slow candidates first, in the
                      ///< predictions as well
  RecoverySettings recovery;  ///< on a stall, the path tracker drives while its prediction lasts
  bool estimate = false;  ///< predict with the follower's delay as DelayEstimator estimates it online
};

/// Throws std::invalid_argument (naming `controller`) for settings out of range.
void validateShield(const ShieldSettings& s, const std::string& controller);

class ShieldedController : public Controller {
 public:
  /// Wraps `leader`; validates the settings (throws std::invalid_argument).
  ShieldedController(std::unique_ptr<Controller> leader, ShieldSettings s, std::string name = "shield");
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  /// With the shield on: builds the prediction world from the nominal model and the first view.
  void start(const EpisodeStart& s) override;
  ControlOutput command(const LeaderView& view) override;
  /// The wrapped leader's figures, with the decisions the shield vetted and changed.
  ControllerStats stats() const override;
  std::optional<GuidanceSettings> guidance() const override { return leader_->guidance(); }
  std::optional<Sensing> sensing() const override { return leader_->sensing(); }
  const Controller& leader() const { return *leader_; }

 private:
  /// A candidate's prediction: decisions the pair lasts without a collision (`safe`) and with
  /// both rims at least the margin from the map (`clear`), horizon + 1 when it lasts the horizon
  /// or the episode ends well; the leader's path progress at its end (with a margin lag); the
  /// follower's and the leader's least rim clearance.
  struct Lasting {
    int safe, clear;
    double progress = 0.0;
    double follower_clear = 0.0;
    double leader_clear = 0.0;
  };
  /// The prediction of holding `candidate` for `hold` decisions, then the leader's own policy,
  /// from this decision's restart.
  Lasting lasts(const Command& candidate);
  /// The same for any policy: `next(d, policy, sim)` gives predicted decision d's command in the
  /// prediction world `sim`, with `policy` a copy of the wrapped leader (null without one) that
  /// `next` hands every predicted view after the first, to decide on (command) or only to take
  /// in (observe).
  template <class NextCommand>
  Lasting predict(NextCommand next);
  /// This decision's candidates: the leader's command, then its alternatives or the table's.
  std::vector<Command> candidates(const Command& proposal) const;
  /// The shield's choice among the candidates, from this decision's restart.
  Command shielded(std::vector<Command> order);
  /// With a berth window: the index of the candidate of the widest berth among the first ones
  /// (`at(k)`: candidate k's prediction); -1: none.
  template <class At>
  int widestBerth(int tried, At at);
  bool preferred(const Lasting& l, const Lasting* first) const;
  /// The command of this decision at `pose`: the recovery's while one runs and its prediction
  /// lasts the horizon, else the shield's choice.
  Command shieldedCommand(const Command& proposal, const Pose2& pose);
  /// What the wait and the hurry look at: the decision and the pair's distance (perceived, or
  /// predicted).
  struct Pace {
    int decision;
    double pair_m;
  };
  static Pace paceOf(const LeaderView& v) { return {v.decision, (v.pose.position() - v.follower.position()).norm()}; }
  static Pace paceOf(const FormationEnv& sim) { return {sim.decision(), sim.pairDistance()}; }
  bool hurrying(const Pace& p) const;
  double slowSpeed(const Pace& p) const;
  Command paced(const Command& c, const Pace& p) const;

  std::unique_ptr<Controller> leader_;
  ShieldSettings s_;
  ActionTable table_;  ///< the candidates of a leader without alternatives
  std::optional<DelayEstimator> estimator_;  ///< with estimate=1
  std::unique_ptr<PredictionWorld> world_;  ///< where predictions run; null: no shield this episode
  Pace now_{0, 0.0};                          ///< this decision's
  StallRecovery recovery_;
  ControllerStats stats_;
};

}  // namespace fb
