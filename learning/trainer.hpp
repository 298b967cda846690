#pragma once
// train_leader's engine. The loop reads top to bottom in Trainer::run (after CleanRL's dqn.py):
// N environments are stepped on the calling thread with epsilon-greedy actions from a copy of the
// online network while a worker thread runs the gradient updates; the two meet once per vector
// step, when the new transitions enter the replay buffer and the actor's copy is refreshed.
// Every hyperparameter lives in TrainSettings; checkpoints hold everything needed to resume.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "learning/diagnostics.hpp"
#include "world/action_table.hpp"
#include "learning/curriculum.hpp"
#include "learning/dqn_agent.hpp"
#include "world/formation_env.hpp"
#include "world/seeding.hpp"

namespace fb {

/// The git commit the programs were built from ("-dirty" with local changes; "unknown").
const char* sourceVersion();

/// The five switches of the paper's Table 2.
inline const std::vector<std::string> kAblations{"no-dueling", "no-per", "no-stacking",
                                                 "no-golden-ratio", "no-follower-safety"};
/// Parses "a,b" into known ablation names; throws std::invalid_argument listing the known ones.
std::vector<std::string> parseAblations(const std::string& csv);

/// Caps of the run's counts, so that every episode and validation index stays inside its seed
/// stream's field (world/seeding.hpp) and the validation sets cannot meet.
constexpr int64_t kMaxEpisodes = 100000000;
constexpr int64_t kMaxValidationEpisodes = 1000000;

struct TrainSettings {
  /// A named set of learner settings beyond the paper's (trainingPresets()); "paper": none.
  std::string preset = "paper";
  int64_t episodes = 40000;        ///< training episodes (paper: 40,000)
  int64_t envs = 12;               ///< parallel environments (paper: 12)
  int64_t seed = 1;                ///< seeds network init, exploration, replay and starts
  bool curriculum = false;         ///< three-phase curriculum (else train on --maps)
  std::string maps = "hard";       ///< map without curriculum: easy|medium|hard|FILE
  std::string ablation;            ///< comma-separated Table 2 switches
  std::string layouts = "spec";    ///< curriculum maps: spec (SPEC section 1) or varied
  std::string backend = "bullet";  ///< collision backend of the training world
  std::string guidance = "gate";   ///< the observation's waypoint: gate (the paper's) or path
  double guidance_lookahead = 1.5; ///< path guidance: look-ahead along the reference path [m]
  double guidance_margin = 0.1;    ///< path guidance: clearance of the path beyond the leader's radius [m]
  std::string sensing = "paper";   ///< what the leader senses: paper (36 features) or follower (57)
  std::string conditions = "nominal";  ///< the condition set every training and validation episode
                                       ///< draws from (SPEC section 10): a name or a .yaml file
  int64_t followers = 1;           ///< followers in every training and validation episode (SPEC section 11)
  std::string formation = "chain"; ///< their shape: chain or wedge
  double formation_weight = 0.3;   ///< r_form's weight per metre of |d_pair - d_des| (paper: 0.3)
  double formation_cap = 1.0;      ///< r_form's cap on |d_pair - d_des| [m] (paper: 1 m, where a
                                   ///< leader that outruns its follower stops paying for it)
  double max_speed = 0.5;          ///< the leader's actions are no faster than this [m/s] (the
                                   ///< paper's table: 0.5; the follower's cap is 0.45)
  double follower_buffer = 0.40;   ///< the follower-safety term fires while the follower's centre
                                   ///< is closer than this to the map [m] (SPEC section 4: 0.40)
  double follower_penalty = 0.5;   ///< ... and charges this per decision (SPEC section 4: 0.5)
  double leader_buffer = 0.25;     ///< a leader-safety term (not the paper's) fires while the
                                   ///< leader's rim clearance is below this [m] ...
  double leader_penalty = 0.0;     ///< ... and charges this per decision (0: off, the paper's)
  double gamma = 0.99;             ///< discount factor
  double lr = 5e-4;                ///< Adam learning rate
  double lr_end = -1.0;            ///< learning rate at the end of the run, linear from lr over
                                   ///< the episodes; negative: lr throughout (the paper's)
  double grad_clip = 10.0;         ///< gradient-norm clip
  double huber_delta = 1.0;        ///< the Huber loss's threshold (the paper's Smooth L1: 1)
  int64_t n_step = 1;              ///< rewards summed per replayed transition (the paper's: 1)
  double tau = 0.005;              ///< Polyak rate of the target network
  /// > 0: the run also keeps an exponential average of the online network's weights at this rate
  /// per update (weight averaging, Nikishin et al. 2018), and validates and saves that network
  /// (model_best.pt, model_last.pt; the online one as model_last_online.pt); 0: the paper's
  double average_tau = 0.0;
  bool double_dqn = AgentSettings{}.double_dqn;  ///< double-DQN target (van Hasselt 2016), as the dueling paper used; 0: eq. 6's max
  int64_t buffer = 100000;         ///< replay capacity
  int64_t batch = 128;             ///< minibatch size
  double per_alpha = 0.6;          ///< PER prioritisation exponent
  double per_beta_start = 0.4;     ///< PER importance correction at the start
  double per_beta_end = 1.0;       ///< ... annealed linearly to this at the end
  double per_eps = 1e-6;           ///< added to |TD| before prioritising
  double per_td_clip = 1.0;        ///< |TD| is capped at this before prioritising (the Huber threshold)
  double eps_start = 1.0;          ///< initial exploration
  double eps_min = 0.02;           ///< minimum exploration
  double eps_decay = 0.9997;       ///< epsilon multiplier per episode
  int64_t learning_starts = 2000;  ///< transitions collected before the first update
  int64_t updates_per_step = 1;    ///< gradient updates per vector step (one step of every env)
  int64_t hidden = 256;            ///< trunk width
  int64_t head = 128;              ///< head width
  double phase1_end = 0.25;        ///< curriculum: end of phase 1 (fraction of episodes)
  double phase2_end = 0.75;        ///< curriculum: end of phase 2 (fraction of episodes)
  double phase1_pair_collision = 0.35;  ///< curriculum: pair-collision distance in phase 1 [m]
  int64_t validate_every = 1000;   ///< greedy validation every this many episodes
  int64_t validation_episodes = 50;  ///< per validation map set (hard, generalization)
  bool keep_validated = false;     ///< also save every validated network (validated/episode-N.pt)
  double checkpoint_minutes = 5.0; ///< checkpoint interval
  double max_minutes = 0.0;        ///< stop cleanly (with a checkpoint) after this long; 0 = no limit
  int64_t stop_after = 0;          ///< stop cleanly at the first step with this many episodes done; 0 = never
  bool hold_at_stop = false;       ///< at stop_after: checkpoint, say so, wait for a signal, then stop
  std::string learner = "native";  ///< who computes each update: native (hand-written) or torch (LibTorch autograd)
  std::string gemm = "openblas";   ///< the native update's matrix products: openblas or onednn (learning/gemm.hpp)
  int64_t update_threads = 0;      ///< threads of each update (1, 2; 0: 2 where there are two cores); same result
  int64_t max_decisions = 400;     ///< episode time limit in decisions
};

/// One named, documented field of TrainSettings, for flags and for the saved settings.
struct SettingField {
  std::string name;
  std::string doc;
  std::variant<int64_t*, double*, bool*, std::string*> value;
};
std::vector<SettingField> settingFields(TrainSettings& s);
std::map<std::string, std::string> settingsAsText(const TrainSettings& s);
/// Throws std::invalid_argument naming the first bad setting.
void validate(const TrainSettings& s);

/// A preset: the settings it changes from the paper's, as flag name and value.
struct TrainingPreset {
  std::string name;
  std::vector<std::pair<std::string, std::string>> settings;
};
/// The presets of --preset ("paper" changes nothing).
const std::vector<TrainingPreset>& trainingPresets();
/// Applies s.preset's settings to those that `given` (a flag name: set on the command line)
/// says the user did not set; throws std::invalid_argument for an unknown preset.
void applyPreset(TrainSettings& s, const std::function<bool(const std::string&)>& given);

/// What the ablations turn into.
struct AgentDesign {
  QNetworkOptions net;
  int stack = 3;
  int features = kObservationSize;  ///< observation size of the world's sensing
  bool prioritized = true;
  ActionTable actions;
  bool follower_safety = true;
};
AgentDesign designFor(const TrainSettings& s);
/// The training world's settings: the run's reward, guidance and sensing switches on the defaults.
EnvSettings envSettingsFor(const TrainSettings& s, const AgentDesign& d);

/// Greedy episodes of a network: how they ended and its Q forecasts against the returns
/// (discount `gamma`). `map_for(i)` and `seed_for(i)` define episode i. Safe to call from several
/// threads with separate networks.
GreedyRecord greedyEpisodes(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& env, double gamma,
                            const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                            int episodes);
/// The number of successes of greedyEpisodes.
int greedySuccesses(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& env,
                    const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                    int episodes);

/// Exploration of an episode: max(eps_min, eps_start * eps_decay^episode).
double epsilonForEpisode(const TrainSettings& s, int64_t episode);
/// PER's beta after `fraction` of the episodes: linear from per_beta_start to per_beta_end.
double perBeta(const TrainSettings& s, double fraction);
/// The learning rate after `fraction` of the episodes: lr, or linear from lr to lr_end when
/// lr_end is not negative.
double learningRate(const TrainSettings& s, double fraction);


struct TrainSummary {
  int64_t episodes_done = 0;
  bool finished = false;       ///< all episodes done (else stopped by --max-minutes or a signal)
  double best_score = -1.0;    ///< best mean validation success
  int64_t best_episode = -1;
  double last_score = -1.0;
  double wall_s = 0.0;         ///< training time over all sessions
};

/// Whether a step is stored in replay as terminal (no bootstrap): successes and collisions are;
/// time-limit truncations are not, since the state itself is not terminal.
inline bool storedAsTerminal(const StepResult& r) { return r.terminated; }

class Trainer {
 public:
  Trainer(TrainSettings s, std::filesystem::path out, bool resume);
  /// Trains until done, the time limit, or a stop request; writes checkpoints, CSVs and models.
  TrainSummary run();
  /// Reads the folder's checkpoint as --resume does and stops before any log is touched; throws
  /// CheckpointError (one line) for a checkpoint that cannot be used. The fuzz target calls it.
  void checkCheckpoint();
  /// Asks run() to checkpoint and return at the next vector step (signal-safe).
  static void requestStop();

 private:
  TrainSettings s_;
  std::filesystem::path out_;
  bool resume_;
};

}  // namespace fb
