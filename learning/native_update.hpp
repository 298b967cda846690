#pragma once
// The learner's update computed by hand instead of by LibTorch's autograd: the same loss (eq. 6-7
// with double DQN, n-step bootstraps and the Huber threshold of AgentSettings), its gradient
// through the dueling heads and the LayerNorm trunk, the gradient-norm clip, Adam and the Polyak
// step, on the torch modules' own parameter memory and on Adam's own state tensors. Matrix
// products go to OpenBLAS (the library LibTorch itself calls) or oneDNN (learning/gemm.hpp), the
// rest are plain loops; LibTorch's per-operator dispatch, autograd graph and temporaries were
// about 40% of an update.
// Checkpoints, model files and the torch path (AgentSettings::learner) see the same tensors.
#include <torch/torch.h>

#include <array>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "learning/gemm.hpp"
#include "learning/q_network.hpp"
#include "learning/replay.hpp"
#include "learning/worker.hpp"

namespace fb {

struct AgentSettings;
struct UpdateStats;

class NativeUpdate {
 public:
  /// Runs the parts on `threads` threads (1: all on the caller's; more: the caller's and a helper),
  /// the matrix products through `gemm`.
  NativeUpdate(const QNetworkOptions& o, int threads, Gemm gemm = Gemm::kOpenBlas)
      : o_(o), gemm_(gemm), helper_(threads > 1 ? std::make_unique<Worker>() : nullptr) {}
  /// One gradient step of `online` on the batch, Adam's state and learning rate from `optim`
  /// (built over online's parameters, in their order), then the Polyak step of `target`.
  UpdateStats update(QNetwork& online, QNetwork& target, torch::optim::Adam& optim, const AgentSettings& s,
                     const ReplayBatch& b);

  /// Floating-point operations (2 m n k per product) of one update's matrix products on a batch:
  /// the online network forward over the batch (and its next states under double DQN), the target
  /// network over the next states, and the backward pass's weight and input gradients (none into
  /// the observations). The rest of an update is elementwise work of a few percent of this.
  static double productFlops(const QNetworkOptions& o, int batch, bool double_dqn);

  /// The batch is always cut in this many parts (rows [k B / parts, (k + 1) B / parts)), each
  /// with its own forward, backward and gradient, summed in part order: the result does not depend
  /// on how many threads run the parts.
  static constexpr int kParts = 2;

 private:
  struct Linear {
    float *w = nullptr, *b = nullptr;    ///< torch's layout: w [out, in] row-major, b [out]
    float *gw = nullptr, *gb = nullptr;  ///< their gradients (online network only)
    int in = 0, out = 0;
  };
  struct Norm {
    float *gamma = nullptr, *beta = nullptr, *ggamma = nullptr, *gbeta = nullptr;
  };
  struct Net {
    std::vector<Linear> trunk;
    std::vector<Norm> norms;
    Linear a1, a2, v1, v2;  ///< advantage (or single Q) head and value head
  };
  /// What a forward pass keeps for the backward pass, per trunk layer and head.
  struct Cache {
    std::vector<std::vector<float>> xhat, rstd, h;  ///< normalised pre-activation, 1/std, ReLU output
    std::vector<float> a1, v1, adv, value, q;
  };
  /// One part of the batch: its rows, activations, gradient and work buffers.
  struct Shard {
    int begin = 0, end = 0;
    Cache online, target;
    std::vector<std::vector<float>> grads;  ///< one per parameter of the online network, in its order
    std::vector<float> x2, next_q, g, dq, da1, dv1, dh, dz;
    double loss = 0.0, q_sum = 0.0;  ///< sums over the part's rows
  };

  /// The network's parameters in place; its gradients in `grads` (resized) unless null.
  Net bind(QNetwork& net, std::vector<std::vector<float>>* grads) const;
  void forward(const Net& n, const float* x, int rows, Cache& c) const;
  /// Forward, loss and backward of one part; its TD errors into st.td_abs.
  void shardPass(const AgentSettings& s, const ReplayBatch& b, const Net& on, const Net& tg, Shard& sh,
                 UpdateStats& st) const;
  /// dL/dq of each of the part's chosen actions into sh.g, with its loss and Q sums.
  void lossGradient(const AgentSettings& s, const ReplayBatch& b, Shard& sh, UpdateStats& st) const;
  void backward(const Net& n, const float* x, int rows, const int64_t* actions, Shard& sh) const;
  /// Sums the parts' gradients into shard 0's; returns the sum's norm.
  double sumGradients();
  /// Adam on the online network with its gradient times `scale` (the clip), then Polyak.
  void adamAndPolyak(QNetwork& online, QNetwork& target, torch::optim::Adam& optim, double tau, float scale);
  /// f(k) for every part k: part 0 on this thread, the others on the helper when there is one.
  void forEachPart(const std::function<void(int)>& f);
  static std::pair<size_t, size_t> share(size_t n, int k);

  QNetworkOptions o_;
  Gemm gemm_;
  std::array<Shard, kParts> shards_;
  std::unique_ptr<Worker> helper_;  ///< runs parts 1.. when update_threads > 1
};

}  // namespace fb
