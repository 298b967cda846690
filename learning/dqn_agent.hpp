#pragma once
// The learner: online and target Q-networks, Adam, the Huber TD loss weighted by importance
// weights (paper eq. 6-7), gradient-norm clipping and Polyak target updates. Terminations cut
// the bootstrap; time-limit truncations keep it (stored as non-terminal transitions).
#include <torch/torch.h>

#include <vector>

#include "learning/native_update.hpp"
#include "learning/q_network.hpp"
#include "learning/replay.hpp"

namespace fb {

/// Who computes an update: the hand-written one (learning/native_update.hpp, the default) or
/// LibTorch's autograd and optimiser (the path it replaced, kept as its test oracle and benchmark).
enum class Learner { kNative, kTorch };

struct AgentSettings {
  double gamma = 0.99;        ///< discount factor
  double lr = 5e-4;           ///< Adam learning rate
  double grad_clip = 10.0;    ///< max gradient norm
  double tau = 0.005;         ///< Polyak rate of the target network
  bool double_dqn = true;     ///< argmax by the online network, value by the target (van Hasselt
                              ///< 2016, as the dueling paper used); false: eq. 6's plain max
  double huber_delta = 1.0;   ///< where the Huber loss turns from squared to linear in |TD|
  bool n_step = false;        ///< transitions sum batch.steps rewards: bootstrap with gamma^steps
  Learner learner = Learner::kNative;
  int update_threads = 1;     ///< threads of a native update (1 or 2); its result does not depend on them
  Gemm gemm = Gemm::kOpenBlas;  ///< the native update's matrix products (learning/gemm.hpp)
};

struct UpdateStats {
  double loss = 0.0;
  double mean_q = 0.0;
  double grad_norm = 0.0;  ///< the gradient's norm before clipping
  std::vector<float> td_abs;  ///< |TD error| per sample, for the priorities
};

class DqnAgent {
 public:
  DqnAgent(const QNetworkOptions& net, const AgentSettings& s);
  /// One gradient step on a batch; returns the TD errors.
  UpdateStats update(const ReplayBatch& batch);
  /// Greedy actions for a batch of stacked observations [n, inputs].
  std::vector<int> greedy(const torch::Tensor& obs);
  /// Sets Adam's learning rate for the following updates.
  void setLearningRate(double lr);
  QNetwork& online() { return online_; }
  QNetwork& target() { return target_; }
  torch::optim::Adam& optimizer() { return optim_; }
  const AgentSettings& settings() const { return s_; }

 private:
  AgentSettings s_;
  QNetwork online_, target_;
  torch::optim::Adam optim_;
  NativeUpdate native_;
  UpdateStats torchUpdate(const ReplayBatch& batch);
};

/// Greedy action of one network for a batch [n, inputs] (no gradient).
std::vector<int> greedyActions(QNetwork& net, const torch::Tensor& obs);

}  // namespace fb
