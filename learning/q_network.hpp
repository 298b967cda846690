#pragma once
// The action-value network of paper 4.1.3: a 3 x (Linear 256, LayerNorm, ReLU) trunk, then a
// value and an advantage stream (Linear 256->128, ReLU, Linear 128->.) combined by eq. 5
// (Wang et al. 2016, "Dueling Network Architectures"), or a single Q head of the same width.
#include <torch/torch.h>

namespace fb {

struct QNetworkOptions {
  int64_t inputs = 108;   ///< observation size x stack depth
  int64_t hidden = 256;   ///< trunk width
  int64_t layers = 3;     ///< trunk depth
  int64_t head = 128;     ///< hidden width of each head
  int64_t actions = 40;
  bool dueling = true;    ///< false: one head (the no-dueling ablation)
};

class QNetworkImpl : public torch::nn::Module {
 public:
  explicit QNetworkImpl(const QNetworkOptions& o);
  /// Q-values, shape [batch, actions].
  torch::Tensor forward(const torch::Tensor& x);
  const QNetworkOptions& options() const { return o_; }

 private:
  QNetworkOptions o_;
  torch::nn::Sequential trunk_{nullptr}, value_{nullptr}, advantage_{nullptr};
};
TORCH_MODULE(QNetwork);

/// Number of trainable parameters.
int64_t parameterCount(QNetwork& net);
/// Copies every parameter and buffer of `from` into `to` (same architecture).
void copyWeights(QNetwork& from, QNetwork& to);
/// to <- (1 - tau) to + tau from (Polyak averaging).
void polyakUpdate(QNetwork& from, QNetwork& to, double tau);

}  // namespace fb
