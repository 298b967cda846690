#pragma once
// Experience replay behind one interface: uniform (the no-per ablation) and proportional
// prioritized replay on a sum tree (Schaul et al. 2015, paper eq. 7).
#include <torch/torch.h>

#include <cstdint>
#include <random>
#include <vector>

namespace fb {

/// A complete binary tree over `capacity` leaves keeping subtree sums and minima, so that a
/// prefix-sum search and the smallest priority are O(log n) and O(1).
class SumTree {
 public:
  explicit SumTree(int64_t capacity);
  void set(int64_t index, double value);
  double get(int64_t index) const { return sum_[leaves_ + index]; }
  double total() const { return sum_[1]; }
  /// Smallest value among the leaves that were set (inf for none).
  double min() const { return min_[1]; }
  /// Largest value among the leaves (0 for none).
  double max() const { return max_[1]; }
  /// The leaf whose cumulative range contains `prefix` (0 <= prefix < total()).
  int64_t find(double prefix) const;
  int64_t capacity() const { return capacity_; }

 private:
  int64_t capacity_, leaves_;
  std::vector<double> sum_, min_, max_;
};

struct ReplayBatch {
  std::vector<int64_t> indices;
  torch::Tensor obs, actions, rewards, next_obs, terminated, weights;
  torch::Tensor steps;  ///< rewards summed per transition (n-step returns; 1 for one-step)
};

class ReplayBuffer {
 public:
  ReplayBuffer(int64_t capacity, int64_t obs_dim);
  virtual ~ReplayBuffer() = default;
  /// Stores one transition, overwriting the oldest when full; `steps` rewards are summed in
  /// `reward` (n-step returns), so it bootstraps with gamma^steps.
  void add(const float* obs, int action, float reward, const float* next_obs, bool terminated, int steps = 1);
  /// A batch with importance weights (all 1 for uniform replay); beta is PER's bias correction.
  virtual ReplayBatch sample(int batch, std::mt19937_64& rng, double beta) = 0;
  /// Feeds back |TD errors| for the sampled indices (ignored by uniform replay).
  virtual void updatePriorities(const std::vector<int64_t>& indices, const std::vector<float>& td_abs);
  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  int64_t obsDim() const { return dim_; }
  /// Checkpointing: the stored transitions and the buffer's own state.
  virtual void save(torch::serialize::OutputArchive& ar) const;
  virtual void load(torch::serialize::InputArchive& ar);
  /// Whether every stored transition has an action in [0, actions), a step count in [1, max_steps]
  /// and a 0/1 terminal flag (a loaded buffer is checked with this before it is sampled).
  bool validContents(int64_t actions, int max_steps) const;

 protected:
  virtual void onAdd(int64_t /*index*/) {}
  ReplayBatch gather(std::vector<int64_t> indices) const;

  int64_t capacity_, dim_, size_ = 0, next_ = 0;
  std::vector<float> obs_, next_obs_, rewards_;
  std::vector<int64_t> actions_;
  std::vector<uint8_t> terminated_, steps_;
};

class UniformReplay final : public ReplayBuffer {
 public:
  using ReplayBuffer::ReplayBuffer;
  ReplayBatch sample(int batch, std::mt19937_64& rng, double beta) override;
};

/// Proportional PER: P(i) = p_i^alpha / sum_k p_k^alpha with p_i = |delta_i| + eps; new
/// transitions enter at the largest priority currently in the buffer (1 while it is empty), so
/// that one early outlier does not keep every later transition at an inflated priority; weights w_i = (N P(i))^-beta divided by
/// the largest weight in the batch; sampling is stratified over `batch` equal segments of the total.
class PrioritizedReplay final : public ReplayBuffer {
 public:
  /// `td_clip`: |TD| is capped at this before prioritising (Schaul et al. prioritise DQN's
  /// clipped error; with the Huber loss, errors beyond 1 do not push harder either).
  PrioritizedReplay(int64_t capacity, int64_t obs_dim, double alpha, double eps = 1e-6, double td_clip = 1.0);
  ReplayBatch sample(int batch, std::mt19937_64& rng, double beta) override;
  void updatePriorities(const std::vector<int64_t>& indices, const std::vector<float>& td_abs) override;
  const SumTree& tree() const { return tree_; }
  /// The priority p (before the exponent) a new transition gets now.
  double maxPriority() const;
  void save(torch::serialize::OutputArchive& ar) const override;
  void load(torch::serialize::InputArchive& ar) override;

 protected:
  void onAdd(int64_t index) override;

 private:
  double alpha_, eps_, td_clip_;
  SumTree tree_;
};

}  // namespace fb
