#pragma once
// The `dqn` leader: greedy actions of a trained model (SPEC section 5), with its own frame stack,
// optionally behind a follower shield.
#include <filesystem>
#include <functional>
#include <memory>

#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "learning/stall_recovery.hpp"
#include "world/controller.hpp"

namespace fb {

/// The follower shield (`dqn:shield=1`): before each decision the leader drives its candidate
/// actions, best Q first, in a copy of the world (the same delayed PD follower, as
/// `ompl:predict=1` does with its plans): the candidate held for `hold` decisions, then the
/// network's greedy actions, `horizon` decisions in all. It takes the first candidate after which
/// neither robot collides within the horizon; when none of the `candidates` does, the one that
/// lasts longest (the higher Q on a tie). With a margin, a candidate that lasts while both robots
/// keep that rim clearance comes first, then one that only avoids collisions. With a berth window
/// (berth_q), the near-best candidates are compared first by the follower's predicted clearance.
/// Off, the leader is the network's greedy policy. The defaults were tuned on 150 generated suite-family rooms
/// outside data/maps/suite.
struct ShieldSettings {
  bool on = false;
  int horizon = 15;     ///< decisions predicted per candidate (3 s)
  int candidates = 40;  ///< actions tried, in order of Q (more than the table: all of them)
  int hold = 5;         ///< decisions each candidate is held (1 s) before the greedy continuation
  double margin_m = 0.0;  ///< rim clearance a prediction keeps to be preferred [m]
  double margin_lag_m = 0.0;  ///< > 0: a candidate that keeps the margin (or the berth window's
                              ///< wider one) is preferred only while its prediction ends no more
                              ///< than this behind the first collision-free candidate's along the
                              ///< map's reference path [m]
  double wait_m = 0.0;  ///< > 0: while the pair is more than d_des + wait_m apart, candidates
                        ///< faster than the follower's speed limit come after the others (a
                        ///< leader that waits for its follower)
  double wait_speed_mps = 0.0;  ///< with a wait, "slow" is no faster than this; 0: the
                                ///< follower's speed limit (a leader capped below it needs less)
  double berth_q = 0.0;  ///< > 0: among the candidates that last the horizon (and keep the
                         ///< margin) whose Q is within this of the first candidate's (the best
                         ///< Q, unless a wait without pace puts slow actions first), the one whose
                         ///< follower keeps the widest predicted rim clearance (counted up to
                         ///< `berth_m`) is taken, the higher Q on a tie
  double berth_m = 0.3;  ///< with berth_q: the follower's rim clearance beyond which candidates
                         ///< are not told apart [m]
  bool berth_pair = false;  ///< with berth_q: the berth is the least rim clearance of both robots,
                            ///< not of the follower alone
  double hurry = 0.0;  ///< > 0: once this fraction of the episode's time limit has passed, the
                      ///< wait and the berth window are off (the leader makes for the goal)
  bool pace = false;  ///< with a wait: slow the chosen command along its own arc (v and w scaled
                      ///< down to "slow") instead of trying the slow actions first, so that the
                      ///< leader keeps the path the network chose, in the predictions as well
  RecoverySettings recovery;    ///< on a stall, the path tracker drives while its prediction lasts
};

/// A leader of limited reach (`dqn:reach=R`): the waypoint's offset (features 0 and 1) is shortened
/// to at most `reach`, its direction kept, and the distance to the goal (feature 2) capped at it,
/// all three in the observation's units (metres over EnvSettings::position_scale_m). A waypoint or
/// goal farther than any in the rooms a network was trained in is then seen as one at the reach,
/// in the same direction; nearer ones are seen as they are.
void limitReach(Observation& features, double reach);

class DqnController final : public Controller {
 public:
  /// Loads and verifies the model (throws ModelError). `reach_m` > 0: limitReach at this many
  /// metres (0: off, the network sees every distance).
  explicit DqnController(const std::filesystem::path& model_path, ShieldSettings shield = {}, double reach_m = 0.0);
  /// Shares an already loaded model (its network is copied, so threads do not share state).
  explicit DqnController(const LoadedModel& model, ShieldSettings shield = {}, double reach_m = 0.0);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  /// With the shield: keeps a mirror of the world, stepped with every command.
  void resetInWorld(const FormationEnv& env, uint64_t seed) override;
  ControlOutput command(const LeaderView& view) override;
  /// With the shield: the decisions it vetted and those where it changed the network's greedy action.
  ControllerStats stats() const override { return stats_; }
  /// The model's guidance: the world must observe for it as it did in training.
  std::optional<GuidanceSettings> guidance() const override { return info_.guidance; }
  /// The model's sensing, which fixes its observation.
  std::optional<Sensing> sensing() const override { return info_.sensing; }
  const ModelInfo& info() const { return info_; }

 private:
  /// The shield's choice from the Q-values of the current stack; `from` is the mirror's state.
  int shielded(const std::vector<double>& from);
  /// Decisions the pair lasts after `action` (held `hold` decisions, then greedy) from the
  /// mirror's state `from` without a collision (`safe`) and with both robots' rim clearance at
  /// least the margin (`clear`); horizon + 1 when it lasts the horizon or ends in success.
  struct Lasting {
    int safe, clear;
    double progress = 0.0;  ///< with a margin lag: the leader's path progress at the end [m]
    double follower_clear = 0.0;  ///< the follower's least rim clearance in the prediction [m]
    double leader_clear = 0.0;    ///< the leader's least rim clearance in the prediction [m]
  };
  Lasting lasts(int action, const std::vector<double>& from);
  /// With berth_q: among the first candidates of `order` within berth_q of the first one's Q, the
  /// one that lasts the horizon, keeps the margin (and is preferred) and whose follower keeps the
  /// widest berth; -1 when there is none (the shield then chooses as without berth_q). `at(k)` is
  /// the prediction of candidate order[k], made once per decision and shared with the shield.
  int widestBerth(const std::vector<int>& order, int tried, const std::function<const Lasting&(int)>& at);
  /// Whether the candidate `l`, which keeps the margin, is preferred: always without a margin
  /// lag; with one, when no collision-free candidate came before it or it ends within the lag of
  /// the first one's progress (`first`).
  bool preferred(const Lasting& l, const Lasting* first) const;
  /// The same for any policy: `next(d)` gives the command of predicted decision d (the
  /// prediction's world is sim_, its frame stack sim_stack_).
  template <class NextCommand>
  Lasting predict(const std::vector<double>& from, NextCommand next);
  /// The command of this decision behind the shield: the recovery's while one runs and its
  /// prediction (the tracker, then the network once the recovery would end) lasts the horizon,
  /// else the shield's action.
  Command shieldedCommand();
  /// `features` as the network is given them: limited to the reach when there is one.
  const Observation& seen(const Observation& features);
  /// Whether `env`'s episode has run past the hurry fraction of its time limit.
  bool hurrying(const FormationEnv& env) const;
  /// The shield's speed limit while the pair in `env` is beyond the wait distance; 0 outside it.
  double slowSpeed(const FormationEnv& env) const;
  /// `c` slowed along its arc to the pace's speed limit in `env` (unchanged without `pace`).
  Command paced(const Command& c, const FormationEnv& env) const;

  ModelInfo info_;
  double reach_m_ = 0.0;
  double reach_ = 0.0;  ///< the reach in the observation's units (0: none)
  Observation seen_;    ///< the last features limited to the reach
  QNetwork net_{nullptr};
  GreedyNetwork fast_;  ///< the decisions: LibTorch-free forward of net_
  FrameStack stack_;
  bool fresh_ = true;
  ShieldSettings shield_;
  std::unique_ptr<FormationEnv> mirror_, sim_;  ///< the world's copy, and the one predictions run in
  FrameStack sim_stack_;
  StallRecovery recovery_;  ///< the recovery, and the progress along the map's path a margin lag needs
  std::vector<float> q_;
  ControllerStats stats_;
};

}  // namespace fb
