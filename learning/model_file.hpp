#pragma once
// The leader model file: a magic line, the header's length, a checksum line (FNV-1a 64 of
// everything after it: header and weights), a YAML header (format tag, observation size, stack
// depth, action table, architecture, ablations, training settings, an example input with its
// expected output, the weights' size and checksum), then the weights as a LibTorch archive.
// Loading verifies the checksum, validates every field before building anything, compares the
// action table with the named one and runs the example, so a truncated, edited, foreign or
// mismatched file is refused with one clear line.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/action_table.hpp"
#include "learning/q_network.hpp"
#include "world/formation_env.hpp"

namespace fb {

inline constexpr const char* kModelFormat = "formation-bench-model/2";

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelInfo {
  QNetworkOptions arch;
  int observation_size = 36;
  int stack = 3;
  ActionTable actions;
  std::vector<std::string> ablations;
  std::map<std::string, std::string> settings;  ///< the training settings, as text
  std::string hash;                             ///< "fnv1a64:<hex>" of the whole file
  GuidanceSettings guidance;                    ///< the waypoint guidance it was trained with (header
                                                ///< fields guidance, guidance_lookahead_m,
                                                ///< guidance_margin_m; absent: gate)
  Sensing sensing = Sensing::kPaper;            ///< what it observed (header field sensing; absent:
                                                ///< paper); fixes observation_size
};

struct LoadedModel {
  ModelInfo info;
  QNetwork net{nullptr};
};

/// The bytes saveModel writes (for writing one network to several files).
std::string modelFileBytes(QNetwork& net, const ModelInfo& info);
/// Writes the model atomically; the example input is a fixed pseudo-random vector.
void saveModel(const std::filesystem::path& path, QNetwork& net, const ModelInfo& info);
/// Loads and verifies a model; throws ModelError naming the file and the problem.
LoadedModel loadModel(const std::filesystem::path& path);
/// The same from the file's bytes; `source` names it in errors.
LoadedModel loadModelFromBytes(const std::string& bytes, const std::string& source);

/// 64-bit FNV-1a of a byte string, as 16 hex digits.
std::string fnv1a64(const std::string& bytes);

}  // namespace fb
