#pragma once
// A LibTorch-free greedy forward pass of the Q-network (Eigen, fp32), for batch-1 acting: the
// dqn controller's decisions and train_leader's validation episodes. Built from a QNetwork's weights, it computes
// the same layers (Linear, LayerNorm with eps 1e-5, ReLU; value and advantage heads combined by
// eq. 5) without LibTorch's per-call dispatch, which dominates a batch-1 decision.
#include <Eigen/Core>
#include <vector>

#include "learning/q_network.hpp"

namespace fb {

class GreedyNetwork {
 public:
  GreedyNetwork() = default;
  explicit GreedyNetwork(QNetwork& net) { load(net); }
  /// Copies the weights of `net` (any architecture QNetwork builds).
  void load(QNetwork& net);
  /// Q-values of `n` inputs (row-major [n, inputs]) into `q` ([n, actions]).
  void qValues(const float* x, int n, float* q);
  /// The greedy action of each of `n` inputs (the first maximum, as torch's argmax).
  std::vector<int> greedy(const float* x, int n);
  int greedy(const float* x) { return greedy(x, 1)[0]; }
  int64_t inputs() const { return o_.inputs; }
  int64_t actions() const { return o_.actions; }

 private:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Columns = Eigen::MatrixXf;  ///< one sample per column
  using Vector = Eigen::VectorXf;
  struct Linear {
    Matrix w;  ///< [out, in]
    Vector b;
  };
  struct Norm {
    Vector gamma, beta;
  };
  /// Q-values of `n` inputs (row-major [n, inputs]) into q_ ([actions, n]).
  void forward(const float* x, int n);
  static void affine(const Linear& l, const Columns& in, Columns& out);

  QNetworkOptions o_;
  std::vector<Linear> trunk_;
  std::vector<Norm> norms_;
  Linear v1_, v2_, a1_, a2_;
  Columns x_, h_, g_, hv_, ha_, v_, q_;  ///< work buffers, reused between calls
};

}  // namespace fb
