#pragma once
// Conditions (SPEC section 10): what the world draws per episode, from the episode's seed, beyond
// the starts: the follower's true parameters (delay, PD gains, speed and turn-rate limits) and the
// noise on the leader's sensing (LiDAR ranges and dropouts, the follower's pose as perceived) and
// on both robots' executed commands. A condition set holds the ranges; `nominal` draws nothing
// and leaves the world exactly as it was.
#include <cstdint>
#include <filesystem>
#include <string>

#include "world/robots.hpp"

namespace fb {

/// A named set of ranges. Spreads are fractions of the nominal value: a gain of nominal g is
/// drawn uniformly in [g (1 - spread), g (1 + spread)]. Noise figures are standard deviations.
struct ConditionSet {
  std::string name = "nominal";
  int delay_min = -1, delay_max = -1;  ///< the follower's delay [decisions], uniform; -1: nominal
  double gain_spread = 0.0;            ///< each of the four PD gains, independently
  double limit_spread = 0.0;           ///< the follower's speed and turn-rate limits, independently
  double lidar_noise_m = 0.0;          ///< Gaussian noise on each range (clamped to [0, range])
  double lidar_dropout = 0.0;          ///< chance a ray reads its maximum range
  double follower_position_noise_m = 0.0;    ///< on each coordinate of the perceived follower pose
  double follower_heading_noise_rad = 0.0;   ///< on its heading
  double actuation_noise = 0.0;  ///< relative: v and w executed as v (1 + n), w (1 + n'), per robot and decision
  /// Whether the set draws anything: false for nominal, whose world is the paper's exactly.
  bool active() const;
  /// Whether any noise is drawn each decision (sensing or actuation).
  bool noisy() const;
};

/// Throws std::invalid_argument naming the first value out of range (delays in [0, 50], spreads
/// in [0, 0.9], noise and dropout finite and non-negative, dropout at most 0.5).
void validate(const ConditionSet& c);

/// Reads a condition set: a name (`nominal`, `realistic`, `harsh`: data_dir/conditions/NAME.yaml)
/// or a YAML file. Throws std::invalid_argument with one line (file, key, reason) on a malformed
/// file, an unknown key or a value out of range.
ConditionSet loadConditions(const std::string& name_or_file, const std::filesystem::path& data_dir);
/// The same from YAML text; `where` names it in errors, `name` is the set's name unless the text
/// gives one.
ConditionSet parseConditions(const std::string& yaml, const std::string& where, const std::string& name = "conditions");

/// One episode's draw: the follower as it truly is, and the seed of its noise.
struct EpisodeConditions {
  FollowerSettings follower;
  uint64_t noise_seed = 0;
};

/// The draw of `set` for the episode whose start seed is `episode_seed` (a stream of its own, so
/// the starts are those of nominal and every controller of a run meets the same draw).
EpisodeConditions drawConditions(const ConditionSet& set, const FollowerSettings& nominal, uint64_t episode_seed);

/// Counter-based noise: the same (seed, counter) gives the same number, with no state to save.
double noiseUniform(uint64_t seed, uint64_t counter);  ///< in [0, 1)
double noiseNormal(uint64_t seed, uint64_t counter);   ///< standard normal (uses counter and counter + 1)

}  // namespace fb
