#pragma once
// The shared evaluator (SPEC section 6): every controller runs the same episodes, defined by
// (map, seed), with the same follower, delay and time limit. Episodes run in parallel; each
// episode's result depends only on its index, never on the thread that ran it.
#include <array>
#include <cmath>
#include <optional>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "eval/registry.hpp"
#include "eval/statistics.hpp"
#include "world/data_dir.hpp"
#include "world/descriptors.hpp"
#include "world/formation_env.hpp"
#include "world/seeding.hpp"

namespace fb {

/// A named source of episode maps.
struct MapSet {
  std::string name;  ///< easy, medium, hard, generalization, or the file/folder given
  std::function<Map(int episode, uint64_t episode_seed)> map_for;
  int fixed_maps = 0;  ///< how many maps a file or folder set cycles through (0: generated per episode)
};

/// easy|medium|hard (data/maps), generalization (one seeded map per episode), a map FILE, or a
/// DIR of *.yaml maps (episode i uses file i mod n, sorted by name). Throws MapError or
/// std::invalid_argument on a missing or malformed map.
MapSet resolveMapSet(const std::string& spec, const std::filesystem::path& data_dir);


/// Refuses (StartError, one line) a map set one of whose maps admits no fair start: draws the
/// start of the first episode on each map of a file or folder set, and of episode 0 otherwise.
void checkStarts(const MapSet& set, const EnvSettings& env, uint64_t seed);

/// One follower's figures over an episode (with several followers; SPEC section 11).
struct FollowerRecord {
  double min_clear_m = 0.0;          ///< least rim clearance to the map
  double buffer_s = 0.0;             ///< time its centre spent within the follower buffer
  double formation_err_mean_m = 0.0, formation_err_max_m = 0.0;  ///< FormationEnv::formationError
  double path_m = 0.0;
};

/// "leader", "follower1" ... for robot numbers 0, 1, ... (FormationEnv::collision); "map" for -1.
std::string robotName(int robot);

struct EpisodeResult {
  int index = 0;
  uint64_t seed = 0;
  std::string map_name;
  Outcome outcome = Outcome::kRunning;
  std::string failure;            ///< the first failure a controller reported (stuck, ...)
  int decisions = 0;
  double time_s = 0.0;            ///< simulated time of the episode
  double final_dist_m = 0.0;      ///< leader to goal at the end
  double leader_path_m = 0.0, follower_path_m = 0.0;
  /// |d_pair - d_des|; with several followers, the worst follower's (the largest mean, the largest)
  double formation_err_mean_m = 0.0, formation_err_max_m = 0.0;
  double leader_min_clear_m = 0.0, follower_min_clear_m = 0.0;  ///< of the followers, the least
  double follower_buffer_s = 0.0;  ///< time the follower's centre spends within the 0.40 m buffer (the worst's)
  std::vector<FollowerRecord> followers;  ///< per follower, with several
  std::string collision;           ///< with several followers: "robot-partner" of a collision (follower2-map)
  double decision_us_mean = 0.0, decision_us_max = 0.0;
  double planning_s = 0.0;
  int plans = 0;
  int shielded = 0, interventions = 0;  ///< decisions a shield vetted, and those it changed
  std::optional<FollowerSettings> true_follower;  ///< the follower the conditions drew (not under nominal)
  std::vector<Pose2> leader_traj, follower_traj;  ///< when recorded
  std::vector<std::vector<Pose2>> other_follower_trajs;  ///< followers 2.. when recorded
  std::vector<float> formation_err_series;        ///< per decision, when recorded
  std::optional<MapDescriptors> map_descriptors;  ///< of the episode's map, when described
  double score = std::nan("");                    ///< BARN-style score, when described
};

/// Success among the episodes of one difficulty bin.
struct DifficultyBinStats {
  int bin = 0;
  int episodes = 0, successes = 0;
  Interval interval;
};

struct EvalOptions {
  int episodes = 500;
  uint64_t seed = 1;
  int delay = 4;                 ///< follower delay in decisions (the true one: leaders assume the nominal)
  bool fixed_delay = true;       ///< false: each episode's delay is the conditions' draw
  int threads = 2;
  int record_trajectories = 1;   ///< episodes (from index 0) whose trajectories are kept
  bool record_formation_series = false;
  EnvSettings env;
  std::function<void(int done, int total)> progress;  ///< called from worker threads
};

/// Runs `options.episodes` episodes of one controller.
std::vector<EpisodeResult> runEpisodes(const ControllerRegistry& registry, const ControllerSpec& spec,
                                       const ControllerContext& ctx, const MapSet& maps,
                                       const EvalOptions& options);

/// One controller on one map set at one delay.
struct RunSummary {
  std::string label;        ///< as given on the command line
  std::string controller;   ///< registry name
  Params params;            ///< in effect
  std::string model, model_hash;
  std::vector<std::string> ablations;
  bool learned = false;
  std::string maps;
  int episodes = 0;
  uint64_t seed = 0;
  int delay = 0;
  bool fixed_delay = true;      ///< false: the delays were the conditions' draws (delay: the nominal)
  std::string conditions = "nominal";  ///< the condition set's name
  bool leader_only = false;     ///< follower and pair collisions did not end episodes
  FormationSettings formation;  ///< the followers' count and shape
  std::vector<FollowerRecord> followers;  ///< with several: per follower, the means over episodes
  std::vector<std::pair<std::string, int>> collisions;  ///< with several: "robot-partner" -> episodes
  std::array<int, 5> counts{};  ///< by kOutcomes order
  std::array<Interval, 5> intervals{};
  MeanStd time_s, final_dist_m, formation_err_m, formation_err_max_m, leader_path_m, follower_path_m,
      leader_min_clear_m, follower_min_clear_m, follower_buffer_s, decision_us, planning_s;
  double decision_us_max = 0.0;
  int shielded = 0, interventions = 0;  ///< over all episodes (shielded: 0 without a shield)
  double interventionRate() const { return shielded ? double(interventions) / shielded : std::nan(""); }
  std::vector<std::pair<std::string, int>> failures;  ///< reason -> episodes
  double score_mean = std::nan("");          ///< over the described episodes
  std::vector<DifficultyBinStats> by_difficulty;  ///< bins with episodes, easiest first
  std::string command;
  double rate(int k) const { return episodes ? double(counts[k]) / episodes : 0.0; }
};

RunSummary summarize(const std::vector<EpisodeResult>& results);

}  // namespace fb
