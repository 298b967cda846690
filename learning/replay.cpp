#include "learning/replay.hpp"

#include "learning/checkpoint_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace fb {

SumTree::SumTree(int64_t capacity) : capacity_(capacity) {
  if (capacity < 1) throw std::invalid_argument("sum tree capacity must be positive");
  leaves_ = 1;
  while (leaves_ < capacity) leaves_ <<= 1;
  sum_.assign(2 * leaves_, 0.0);
  min_.assign(2 * leaves_, std::numeric_limits<double>::infinity());
  max_.assign(2 * leaves_, 0.0);
}

void SumTree::set(int64_t index, double value) {
  int64_t i = leaves_ + index;
  sum_[i] = value;
  min_[i] = value;
  max_[i] = value;
  for (i >>= 1; i >= 1; i >>= 1) {
    sum_[i] = sum_[2 * i] + sum_[2 * i + 1];
    min_[i] = std::min(min_[2 * i], min_[2 * i + 1]);
    max_[i] = std::max(max_[2 * i], max_[2 * i + 1]);
  }
}

int64_t SumTree::find(double prefix) const {
  int64_t i = 1;
  while (i < leaves_) {
    if (prefix < sum_[2 * i] || sum_[2 * i + 1] <= 0.0) {
      i = 2 * i;
    } else {
      prefix -= sum_[2 * i];
      i = 2 * i + 1;
    }
  }
  return std::min(i - leaves_, capacity_ - 1);
}

ReplayBuffer::ReplayBuffer(int64_t capacity, int64_t obs_dim) : capacity_(capacity), dim_(obs_dim) {
  if (capacity < 1 || obs_dim < 1) throw std::invalid_argument("replay capacity and size must be positive");
  obs_.resize(capacity * dim_);
  next_obs_.resize(capacity * dim_);
  rewards_.resize(capacity);
  actions_.resize(capacity);
  terminated_.resize(capacity);
  steps_.assign(capacity, 1);
}

void ReplayBuffer::add(const float* obs, int action, float reward, const float* next_obs, bool terminated, int steps) {
  if (steps < 1 || steps > 255) throw std::invalid_argument("replay: a transition sums 1 to 255 rewards");
  const int64_t i = next_;
  std::memcpy(&obs_[i * dim_], obs, dim_ * sizeof(float));
  std::memcpy(&next_obs_[i * dim_], next_obs, dim_ * sizeof(float));
  actions_[i] = action;
  rewards_[i] = reward;
  terminated_[i] = terminated ? 1 : 0;
  steps_[i] = static_cast<uint8_t>(steps);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  onAdd(i);
}

void ReplayBuffer::updatePriorities(const std::vector<int64_t>&, const std::vector<float>&) {}

ReplayBatch ReplayBuffer::gather(std::vector<int64_t> indices) const {
  const int64_t b = static_cast<int64_t>(indices.size());
  ReplayBatch r;
  r.obs = torch::empty({b, dim_});
  r.next_obs = torch::empty({b, dim_});
  r.actions = torch::empty({b, 1}, torch::kInt64);
  r.rewards = torch::empty({b});
  r.terminated = torch::empty({b});
  r.steps = torch::empty({b});
  float* st = r.steps.data_ptr<float>();
  float* o = r.obs.data_ptr<float>();
  float* n = r.next_obs.data_ptr<float>();
  int64_t* a = r.actions.data_ptr<int64_t>();
  float* rw = r.rewards.data_ptr<float>();
  float* d = r.terminated.data_ptr<float>();
  for (int64_t k = 0; k < b; ++k) {
    const int64_t i = indices[k];
    std::memcpy(o + k * dim_, &obs_[i * dim_], dim_ * sizeof(float));
    std::memcpy(n + k * dim_, &next_obs_[i * dim_], dim_ * sizeof(float));
    a[k] = actions_[i];
    rw[k] = rewards_[i];
    d[k] = terminated_[i];
    st[k] = steps_[i];
  }
  r.indices = std::move(indices);
  return r;
}

namespace {
template <class T>
torch::Tensor blob(const std::vector<T>& v, torch::Dtype t) {
  return torch::from_blob(const_cast<T*>(v.data()), {static_cast<int64_t>(v.size())}, t).clone();
}
/// Reads the entry `key` into `v`, checked for type and length first.
template <class T>
bool unblob(torch::serialize::InputArchive& ar, const std::string& key, torch::Dtype type, std::vector<T>& v,
            bool optional = false) {
  torch::Tensor t;
  if (optional) {
    if (!tryReadChecked(ar, key, type, t, static_cast<int64_t>(v.size()))) return false;
  } else {
    t = readChecked(ar, key, type, static_cast<int64_t>(v.size()));
  }
  std::memcpy(v.data(), t.data_ptr(), v.size() * sizeof(T));
  return true;
}
}  // namespace

void ReplayBuffer::save(torch::serialize::OutputArchive& ar) const {
  ar.write("replay_meta", torch::tensor({capacity_, dim_, size_, next_}, torch::kInt64));
  ar.write("replay_obs", blob(obs_, torch::kFloat32));
  ar.write("replay_next_obs", blob(next_obs_, torch::kFloat32));
  ar.write("replay_rewards", blob(rewards_, torch::kFloat32));
  ar.write("replay_actions", blob(actions_, torch::kInt64));
  ar.write("replay_terminated", blob(terminated_, torch::kUInt8));
  ar.write("replay_steps", blob(steps_, torch::kUInt8));
}

void ReplayBuffer::load(torch::serialize::InputArchive& ar) {
  const torch::Tensor meta = readChecked(ar, "replay_meta", torch::kInt64, 4);
  auto m = meta.accessor<int64_t, 1>();
  if (m[0] != capacity_ || m[1] != dim_) throw CheckpointError("checkpoint replay buffer has another capacity or size");
  if (m[2] < 0 || m[2] > capacity_ || m[3] < 0 || m[3] >= capacity_ || (m[2] < capacity_ && m[3] != m[2]))
    throw CheckpointError("checkpoint replay buffer's fill and write position are out of range");
  unblob(ar, "replay_obs", torch::kFloat32, obs_);
  unblob(ar, "replay_next_obs", torch::kFloat32, next_obs_);
  unblob(ar, "replay_rewards", torch::kFloat32, rewards_);
  unblob(ar, "replay_actions", torch::kInt64, actions_);
  unblob(ar, "replay_terminated", torch::kUInt8, terminated_);
  if (!unblob(ar, "replay_steps", torch::kUInt8, steps_, true))  // a checkpoint from before n-step returns: all 1
    std::fill(steps_.begin(), steps_.end(), uint8_t{1});
  size_ = m[2];
  next_ = m[3];
}

bool ReplayBuffer::validContents(int64_t actions, int max_steps) const {
  for (int64_t i = 0; i < size_; ++i)
    if (actions_[i] < 0 || actions_[i] >= actions || steps_[i] < 1 || steps_[i] > max_steps || terminated_[i] > 1) return false;
  return true;
}

ReplayBatch UniformReplay::sample(int batch, std::mt19937_64& rng, double) {
  if (size_ == 0) throw std::logic_error("sampling an empty replay buffer");
  std::uniform_int_distribution<int64_t> u(0, size_ - 1);
  std::vector<int64_t> idx(batch);
  for (auto& i : idx) i = u(rng);
  ReplayBatch r = gather(std::move(idx));
  r.weights = torch::ones({batch});
  return r;
}

PrioritizedReplay::PrioritizedReplay(int64_t capacity, int64_t obs_dim, double alpha, double eps, double td_clip)
    : ReplayBuffer(capacity, obs_dim), alpha_(alpha), eps_(eps), td_clip_(td_clip), tree_(capacity) {
  if (!(alpha >= 0) || !(eps > 0) || !(td_clip > 0))
    throw std::invalid_argument("PER alpha must be >= 0, eps and the TD clip > 0");
}

double PrioritizedReplay::maxPriority() const {
  const double m = tree_.max();
  return m > 0.0 ? std::pow(m, 1.0 / std::max(alpha_, 1e-12)) : 1.0;
}

void PrioritizedReplay::onAdd(int64_t index) {
  const double m = tree_.max();
  tree_.set(index, m > 0.0 ? m : 1.0);
}

ReplayBatch PrioritizedReplay::sample(int batch, std::mt19937_64& rng, double beta) {
  if (size_ == 0) throw std::logic_error("sampling an empty replay buffer");
  const double total = tree_.total();
  const double segment = total / batch;
  std::vector<int64_t> idx(batch);
  std::vector<double> prob(batch);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < batch; ++k) {
    const double prefix = std::min(segment * (k + u(rng)), std::nextafter(total, 0.0));
    int64_t i = tree_.find(prefix);
    if (i >= size_) i = size_ - 1;
    idx[k] = i;
    prob[k] = tree_.get(i) / total;
  }
  ReplayBatch r = gather(std::move(idx));
  // w_k = (N P(k))^-beta, divided by the largest weight in the batch so that they only scale
  // updates down. (Dividing by the buffer-wide maximum instead lets one near-zero priority shrink
  // every update by orders of magnitude as beta grows, which stalls learning.)
  const double n = static_cast<double>(size_);
  std::vector<double> w(batch);
  double max_w = 0.0;
  for (int k = 0; k < batch; ++k) max_w = std::max(max_w, w[k] = std::pow(n * prob[k], -beta));
  r.weights = torch::empty({batch});
  float* out = r.weights.data_ptr<float>();
  for (int k = 0; k < batch; ++k) out[k] = static_cast<float>(w[k] / max_w);
  return r;
}

void PrioritizedReplay::updatePriorities(const std::vector<int64_t>& indices, const std::vector<float>& td) {
  for (size_t k = 0; k < indices.size(); ++k) {
    const double p = std::min(std::abs(static_cast<double>(td[k])), td_clip_) + eps_;
    tree_.set(indices[k], std::pow(p, alpha_));
  }
}

void PrioritizedReplay::save(torch::serialize::OutputArchive& ar) const {
  ReplayBuffer::save(ar);
  std::vector<double> leaves(capacity_);
  for (int64_t i = 0; i < capacity_; ++i) leaves[i] = tree_.get(i);
  ar.write("per_leaves", blob(leaves, torch::kFloat64));
}

void PrioritizedReplay::load(torch::serialize::InputArchive& ar) {
  ReplayBuffer::load(ar);
  const torch::Tensor leaves = readChecked(ar, "per_leaves", torch::kFloat64, capacity_);
  const double* l = leaves.data_ptr<double>();
  tree_ = SumTree(capacity_);
  for (int64_t i = 0; i < size_; ++i) {
    if (!(l[i] >= 0) || !std::isfinite(l[i])) throw CheckpointError("checkpoint priority " + std::to_string(i) + " is not a finite non-negative number");
    tree_.set(i, l[i]);
  }
}

}  // namespace fb
