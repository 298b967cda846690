#pragma once
// The `dqn` leader: greedy actions of a trained model (SPEC section 5), with its own frame stack.
// A follower shield (shield/) wears it through the Controller interface: its actions in order of
// Q as the candidates, and a copy of it to continue a prediction.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "world/controller.hpp"

namespace fb {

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
  explicit DqnController(const std::filesystem::path& model_path, double reach_m = 0.0);
  /// Shares an already loaded model (its network is copied, so threads do not share state).
  explicit DqnController(const LoadedModel& model, double reach_m = 0.0);
  void reset(const Map& map, const Pose2& leader_start, uint64_t seed) override;
  void start(const EpisodeStart& s) override;
  /// The greedy action of the frame stack with this decision's features pushed.
  ControlOutput command(const LeaderView& view) override;
  /// Every action in order of this decision's Q-values (the greedy one first).
  std::vector<Command> alternatives() const override;
  /// A copy sharing the network, with this frame stack: a shield's prediction continues with it.
  std::unique_ptr<Controller> clone() const override { return std::make_unique<DqnController>(*this); }
  /// Pushes the view's features without deciding.
  void observe(const LeaderView& view) override;
  /// The model's guidance: the world must observe for it as it did in training.
  std::optional<GuidanceSettings> guidance() const override { return model_->info.guidance; }
  /// The model's sensing, which fixes its observation.
  std::optional<Sensing> sensing() const override { return model_->info.sensing; }
  const ModelInfo& info() const { return model_->info; }

 private:
  /// The parts its copies share: the model's description and the LibTorch-free network (whose
  /// work buffers a copy reuses; copies run in their original's thread).
  struct Shared {
    ModelInfo info;
    GreedyNetwork fast;
  };
  /// `features` as the network is given them: limited to the reach when there is one.
  const Observation& seen(const Observation& features);

  std::shared_ptr<Shared> model_;
  double reach_m_ = 0.0;
  double reach_ = 0.0;  ///< the reach in the observation's units (0: none)
  Observation seen_;    ///< the last features limited to the reach
  FrameStack stack_;
  bool fresh_ = true;
  std::vector<float> q_;  ///< this decision's Q-values
};

}  // namespace fb
