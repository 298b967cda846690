#pragma once
// The one interface every leader controller implements (SPEC section 5, after Nav2's controller
// plugins): reset with the map and the episode's start, then a command at every decision from what
// the leader knows. The world saturates commands and runs the follower; controllers do neither.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>
#include <optional>
#include <string>

#include "world/formation_env.hpp"

namespace fb {

/// Expected failures a controller can report instead of hanging (the episode goes on; the
/// evaluator records the first reported failure as the episode's failure reason).
enum class ControlStatus { kOk, kStuck, kOscillating, kNoPlan };
const char* controlStatusName(ControlStatus s);

struct ControlOutput {
  Command command;
  ControlStatus status = ControlStatus::kOk;
};

/// Per-episode figures a controller may report (planning time for planners).
struct ControllerStats {
  double planning_time_s = 0.0;
  int plans = 0;
  int shielded = 0;       ///< decisions a follower shield vetted
  int interventions = 0;  ///< of those, the decisions whose executed command was not the
                          ///< wrapped leader's own proposal (its greedy action)
};

/// The follower model a leader may use (SPEC section 10): the world's settings with the
/// follower's nominal parameters and delay and no conditions, never what an episode drew. Only
/// the evaluator (and tests) make one, from the settings a run was configured with.
class NominalModel {
 public:
  explicit NominalModel(EnvSettings settings) : s_(std::move(settings)) { s_.conditions = ConditionSet{}; }
  const EnvSettings& settings() const { return s_; }

 private:
  EnvSettings s_;
};

/// What a leader knows as an episode starts: the nominal model, its first view (the map, its
/// pose, the perceived follower pose, its sensors) and the episode's seed.
struct EpisodeStart {
  const NominalModel& model;
  const LeaderView& view;
  uint64_t seed;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Starts an episode: the map, the leader's start pose and the episode's seed (for any
  /// randomness of the controller, so an episode is reproducible).
  virtual void reset(const Map& map, const Pose2& leader_start, uint64_t seed) = 0;
  /// Starts an episode with all a leader may know (SPEC section 10), for controllers that predict
  /// the follower with the nominal model. The evaluator calls this; by default it is
  /// reset(map, pose, seed). No controller is handed the world itself.
  virtual void start(const EpisodeStart& s) { reset(*s.view.map, s.view.pose, s.seed); }
  /// The command for this decision.
  virtual ControlOutput command(const LeaderView& view) = 0;
  virtual ControllerStats stats() const { return {}; }
  /// The waypoint guidance the controller needs the world to give it (a learned leader's, as
  /// recorded in its model file); nullopt: the world's setting. Guidance changes what the leader
  /// observes and where view.waypoint points, never the physics or the outcome rules.
  virtual std::optional<GuidanceSettings> guidance() const { return std::nullopt; }
  /// What the controller needs the world to sense for it (a learned leader's, as recorded in its
  /// model file); nullopt: the world's setting. Like guidance, it changes only the observation.
  virtual std::optional<Sensing> sensing() const { return std::nullopt; }

  // What a shield (shield/) may ask of the leader it wraps.
  /// This decision's candidates, best first, the first being the command just returned (a DQN:
  /// every action in order of Q); empty: the shield orders its own candidates.
  virtual std::vector<Command> alternatives() const { return {}; }
  /// A copy in the current state whose commands continue this leader's policy in a prediction;
  /// null: predictions hold the candidate throughout.
  virtual std::unique_ptr<Controller> clone() const { return nullptr; }
  /// Takes in a decision's view without deciding (a copy in a prediction, while a candidate is
  /// held); by default command(), its result dropped.
  virtual void observe(const LeaderView& view) { command(view); }
};

/// How the evaluator starts a controller's episode on `env` after env.reset(): with the nominal
/// model of the world's settings and the world's first view. The controller gets neither the
/// world nor the episode's draw of conditions.
void startEpisode(Controller& c, const FormationEnv& env, uint64_t seed);

}  // namespace fb
