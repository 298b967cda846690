#pragma once
// The `dqn` leader: greedy actions of a trained model (SPEC section 5), with its own frame stack.
#include <filesystem>

#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "world/controller.hpp"

namespace fb {

class DqnController final : public Controller {
 public:
  /// Loads and verifies the model (throws ModelError).
  explicit DqnController(const std::filesystem::path& model_path);
  /// Shares an already loaded model (its network is copied, so threads do not share state).
  explicit DqnController(const LoadedModel& model);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  ControlOutput command(const LeaderView& view) override;
  /// The model's guidance: the world must observe for it as it did in training.
  std::optional<GuidanceSettings> guidance() const override { return info_.guidance; }
  /// The model's sensing, which fixes its observation.
  std::optional<Sensing> sensing() const override { return info_.sensing; }
  const ModelInfo& info() const { return info_; }

 private:
  ModelInfo info_;
  QNetwork net_{nullptr};
  GreedyNetwork fast_;  ///< the decisions: LibTorch-free forward of net_
  FrameStack stack_;
  bool fresh_ = true;
};

}  // namespace fb
