#pragma once
// One comparison as `compare` and the Python module's compare() run it: the request (controllers,
// map sets, episodes, seed, delays, conditions), validated into a plan before any episode runs,
// then every controller on every map set and delay over the same episodes.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "eval/evaluator.hpp"
#include "eval/report.hpp"
#include "learning/model_file.hpp"

namespace fb {

struct CompareRequest {
  std::vector<std::string> controllers{"dqn", "apf", "ompl"};  ///< NAME, NAME:key=value,... or presets
  std::vector<std::string> maps{"hard"};                       ///< map sets (resolveMapSet)
  int episodes = 500;
  uint64_t seed = 1;
  int delay = -1;                   ///< the follower's true delay; -1: the conditions' draw
  std::vector<int> delays;          ///< a delay sweep (empty: none)
  std::string conditions = "nominal";  ///< a condition set's name or file
  std::string model;                ///< the default model of dqn ("": data/models/leader.pt)
  std::string backend = "bullet";
  int threads = 2;
  int trajectories = 3;             ///< episodes whose trajectories are kept per run
  bool leader_only = false;
  int followers = 1;                ///< 1 to 4 (SPEC section 11)
  std::string formation = "chain";  ///< chain or wedge
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const CompareRequest& r);

/// A request resolved and checked: presets read, models loaded, map sets resolved, starts drawn.
struct ComparePlan {
  CompareRequest request;
  std::vector<int> delays;
  bool sweep = false;
  bool fixed_delay = true;  ///< false: the conditions draw each episode's delay
  ControllerContext ctx;
  std::vector<ControllerSpec> specs;
  std::vector<Params> params;
  std::vector<ModelInfo> models;  ///< of the learned controllers (default-constructed otherwise)
  std::vector<std::filesystem::path> model_paths;
  std::vector<MapSet> map_sets;
  std::vector<std::vector<std::optional<MapDescriptors>>> descriptors;  ///< per map set, per episode
  EnvSettings env;
  uint64_t seed() const { return request.seed; }
};

/// Validates everything before running anything; throws std::invalid_argument, MapError,
/// ModelError or StartError with one line.
ComparePlan planComparison(const CompareRequest& r, const ControllerRegistry& registry,
                           const std::filesystem::path& data_dir);

struct Comparison {
  std::vector<RunSummary> runs;                   ///< map set, then delay, then controller
  std::vector<std::vector<EpisodeResult>> episodes;  ///< per run
  std::vector<PairedRecord> paired;
};

/// `progress(what)`: a progress callback for one run (null: none).
using ProgressFactory = std::function<std::function<void(int, int)>(const std::string& what)>;
Comparison runComparison(const ComparePlan& p, const ControllerRegistry& registry,
                         const ProgressFactory& progress = nullptr);

}  // namespace fb
