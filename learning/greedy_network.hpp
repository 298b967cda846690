#pragma once
// A LibTorch-free greedy forward pass of the Q-network (fp32), for acting: the dqn controller's
// decisions, train_leader's actor and its validation episodes. Built from a QNetwork's weights,
// it computes the same layers (Linear, LayerNorm with eps 1e-5, ReLU; value and advantage heads
// combined by eq. 5) with the dense kernel of learning/dense_kernel.hpp, without LibTorch's
// per-call dispatch, which dominates a decision of a few samples.
#include <vector>

#include "learning/dense_kernel.hpp"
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
  int greedy(const float* x);
  int64_t inputs() const { return o_.inputs; }
  int64_t actions() const { return o_.actions; }

 private:
  using Dense = kernel::DenseWeights;
  struct Norm {
    std::vector<float> gamma, beta;
  };
  /// Q-values of `n` inputs (row-major [n, inputs]) into q_ ([n, stride of a2_]).
  void forward(const float* x, int n);
  /// Layer `l` on n samples of `in` (stride in_stride) into `out`, resized to [n, l.out_pad].
  static void apply(const Dense& l, const float* in, int in_stride, int n, std::vector<float>& out, bool relu);
  /// LayerNorm then ReLU over the first `width` entries of each of n rows of h (stride `stride`).
  static void normRelu(const Norm& norm, int width, int stride, int n, float* h);
  int greedyRow(int row) const;

  QNetworkOptions o_;
  std::vector<Dense> trunk_;
  std::vector<Norm> norms_;
  Dense v1_, v2_, a1_, a2_;
  std::vector<float> h_, g_, hv_, ha_, v_, q_;  ///< work buffers, reused between calls
};

}  // namespace fb
