#pragma once
// The C++ side of the Python module's environments (SPEC section 12), free of pybind11: one
// world with its episode counter, frame stack and action table (EnvCore), and a vector of them
// stepped in C++ threads with Gymnasium's auto-reset (VectorCore). Episode k of base seed S is
// the evaluator's episode k of seed S: the same map (MapSet::map_for) and starts and conditions
// (episodeSeed(S, k)), so a policy meets in Python the episodes `compare` scores it on.
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "eval/evaluator.hpp"
#include "learning/frame_stack.hpp"
#include "world/action_table.hpp"
#include "world/formation_env.hpp"

namespace fb::pyenv {

/// What an environment is made of; every field is checked by EnvCore's constructor.
struct EnvConfig {
  std::string maps = "hard";    ///< a map set (resolveMapSet), unless `map_list` is given
  std::vector<Map> map_list;    ///< maps given directly (episode k uses map k mod n)
  uint64_t seed = 0;            ///< base seed of the episodes
  int delay = -1;               ///< the follower's true delay; -1: the conditions' draw (nominal: 4)
  std::string conditions = "nominal";
  int followers = 1;             ///< 1 to 4 (SPEC section 11); the observation shows the first
  std::string formation = "chain";  ///< chain or wedge
  std::string sensing = "paper", guidance = "gate", actions = "golden";
  double guidance_lookahead_m = 1.5, guidance_margin_m = 0.1;  ///< under path guidance
  int stack = 1;                ///< observations stacked, oldest first (a DQN of the paper: 3)
  std::string backend = "bullet";
  int max_decisions = 400;
};

/// The world's settings of a configuration (throws std::invalid_argument on a bad field).
EnvSettings envSettings(const EnvConfig& c, const std::filesystem::path& data_dir);

class EnvCore {
 public:
  EnvCore(const EnvConfig& c, const std::filesystem::path& data_dir);
  int observationSize() const { return stack_.size(); }
  int featureSize() const { return stack_.features(); }
  const ActionTable& actions() const { return actions_; }
  /// Starts the next episode (`seed`: a new base seed, from episode 0; `episode`: this episode
  /// index of the base seed) and writes its observation to obs[observationSize()].
  void reset(std::optional<uint64_t> seed, std::optional<int> episode, float* obs);
  struct Step {
    double reward = 0;
    bool terminated = false, truncated = false;
    Outcome outcome = Outcome::kRunning;
  };
  /// One decision with action index `action` (std::invalid_argument outside [0, n)).
  Step step(int64_t action, float* obs);
  /// Whether the episode has ended (or none has started).
  bool done() const { return !started_ || env_.outcome() != Outcome::kRunning; }
  const FormationEnv& world() const { return env_; }
  int episode() const { return episode_; }
  uint64_t baseSeed() const { return base_seed_; }
  uint64_t episodeSeed() const;
  const StepResult& last() const { return last_; }
  double episodeReturn() const { return return_; }
  /// The episode's poses so far, one per decision from its start (what render() draws).
  const std::vector<Pose2>& leaderPath() const { return leader_path_; }
  const std::vector<Pose2>& followerPath() const { return follower_path_; }

 private:
  void write(float* obs) const;
  MapSet maps_;
  FormationEnv env_;
  ActionTable actions_;
  FrameStack stack_;
  uint64_t base_seed_ = 0;
  int episode_ = -1;
  bool started_ = false;
  StepResult last_;
  double return_ = 0;
  std::vector<Pose2> leader_path_, follower_path_;
};

/// n worlds stepped by a pool of threads. Auto-reset (Gymnasium's vector API): kNextStep (its
/// default) resets a world that ended at the next step, which then returns the first observation
/// with reward 0 and both flags false, ignoring its action; kSameStep resets it in the step it
/// ends and hands its last observation back separately.
enum class Autoreset { kNextStep, kSameStep };

class VectorCore {
 public:
  VectorCore(int n, const EnvConfig& c, const std::filesystem::path& data_dir, int threads, Autoreset mode);
  ~VectorCore();
  VectorCore(const VectorCore&) = delete;
  VectorCore& operator=(const VectorCore&) = delete;
  int size() const { return static_cast<int>(envs_.size()); }
  Autoreset autoreset() const { return mode_; }
  EnvCore& env(int i) { return *envs_[i]; }
  /// Resets every world (world i's base seed: seed + i) into obs[n, observationSize()].
  void reset(std::optional<uint64_t> seed, float* obs);
  struct Out {
    float* obs;              ///< [n, observation size]
    double* reward;          ///< [n]
    bool* terminated;        ///< [n]
    bool* truncated;         ///< [n]
    int8_t* outcome;         ///< [n]: 0 running, else 1 + the outcome's index in kOutcomes
    float* final_obs;        ///< kSameStep: [n, observation size], the ended worlds' last observations (else unused)
    bool* has_final;         ///< kSameStep: [n] (else unused)
  };
  /// One step of every world; actions[n] are checked before any world moves. Calls from several
  /// threads (Python releases the GIL here) take turns.
  void step(const int64_t* actions, const Out& out);

 private:
  void parallel(const std::function<void(int)>& f);
  void work(int worker);
  std::vector<std::unique_ptr<EnvCore>> envs_;
  Autoreset mode_;
  int obs_size_;
  // The pool: workers 1..threads-1 (the caller is worker 0), one job at a time.
  std::vector<std::thread> pool_;
  std::mutex m_;
  std::condition_variable wake_, finished_;
  const std::function<void(int)>* job_ = nullptr;
  uint64_t generation_ = 0;
  int pending_ = 0;
  bool quit_ = false;
  std::vector<std::exception_ptr> errors_;
  int threads_;
  std::mutex call_m_;  ///< one reset() or step() at a time
};

}  // namespace fb::pyenv
