#pragma once
// Helpers shared by the learning tests: scratch folders, small files, a saved model, an open room.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "world/action_table.hpp"
#include "learning/model_file.hpp"
#include "learning/q_network.hpp"

namespace fb {

inline std::filesystem::path tempDir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("fb_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// The model header of the paper's network: 36 features, 3 frames, the golden-ratio table.
inline ModelInfo paperModelInfo() { return {QNetworkOptions{}, 36, 3, goldenRatioActions(), {}, {{"episodes", "1"}}, "", {}}; }

/// A fresh network of `info.arch`, drawn after torch::manual_seed(seed), saved with `info` as dir/name.
inline std::filesystem::path savedModel(const std::filesystem::path& dir, const ModelInfo& info = paperModelInfo(),
                                        const std::string& name = "m.pt", uint64_t seed = 3) {
  torch::manual_seed(seed);
  QNetwork net(info.arch);
  const auto path = dir / name;
  saveModel(path, net, info);
  return path;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

/// An open 5 x 4 m room, goal 2.5 m ahead of the start region, no gates.
inline std::filesystem::path openMapFile(const std::filesystem::path& dir) {
  const auto p = dir / "open.yaml";
  spit(p, R"(format: formation-bench-map/1
name: open
bounds: {min: [0, 0], max: [5, 4]}
obstacles:
  - {center: [2.5, -0.05], size: [5.2, 0.1], yaw: 0}
  - {center: [2.5, 4.05], size: [5.2, 0.1], yaw: 0}
gates: []
goal: {position: [4.0, 2.0], tolerance: 0.3}
start:
  leader: {x: [1.4, 1.6], y: [1.8, 2.2], yaw: [-0.3, 0.3]}
  follower_max_distance: 0.8
)");
  return p;
}

}  // namespace fb
