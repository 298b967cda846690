#include "learning/greedy_network.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace fb {
namespace {

void toVector(const torch::Tensor& t, std::vector<float>& v) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  v.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

void toDense(const torch::Tensor& weight, const torch::Tensor& bias, kernel::DenseWeights& l) {
  const torch::Tensor w = weight.detach().to(torch::kFloat32).contiguous();
  const torch::Tensor b = bias.detach().to(torch::kFloat32).contiguous();
  kernel::packDense(w.data_ptr<float>(), b.data_ptr<float>(), static_cast<int>(w.size(0)), static_cast<int>(w.size(1)), l);
}

}  // namespace

void GreedyNetwork::load(QNetwork& net) {
  o_ = net->options();
  std::map<std::string, torch::Tensor> p;
  for (const auto& kv : net->named_parameters()) p[kv.key()] = kv.value();
  auto at = [&](const std::string& k) -> const torch::Tensor& {
    const auto it = p.find(k);
    if (it == p.end()) throw std::invalid_argument("Q-network without parameter " + k);
    return it->second;
  };
  auto linear = [&](const std::string& k, Dense& l) { toDense(at(k + ".weight"), at(k + ".bias"), l); };
  trunk_.resize(o_.layers);  // reloading the same architecture reuses every buffer
  norms_.resize(o_.layers);
  for (int64_t i = 0; i < o_.layers; ++i) {  // trunk modules: Linear, LayerNorm, ReLU per layer
    linear("trunk." + std::to_string(3 * i), trunk_[i]);
    const std::string n = "trunk." + std::to_string(3 * i + 1);
    toVector(at(n + ".weight"), norms_[i].gamma);
    toVector(at(n + ".bias"), norms_[i].beta);
  }
  const std::string head = o_.dueling ? "advantage" : "q";
  linear(head + ".0", a1_);
  linear(head + ".2", a2_);
  if (o_.dueling) {
    linear("value.0", v1_);
    linear("value.2", v2_);
  }
}

void GreedyNetwork::apply(const Dense& l, const float* in, int in_stride, int n, std::vector<float>& out, bool relu) {
  out.resize(static_cast<size_t>(n) * l.out_pad);
  kernel::dense(l, in, in_stride, n, out.data(), l.out_pad, relu);
}

void GreedyNetwork::normRelu(const Norm& norm, int width, int stride, int n, float* h) {
  // LayerNorm over each sample: biased variance, eps 1e-5 as torch's default.
  const float* gamma = norm.gamma.data();
  const float* beta = norm.beta.data();
  for (int s = 0; s < n; ++s) {
    float* row = h + static_cast<size_t>(s) * stride;
    const float mean = kernel::laneSum<8>(width, [row](int k) { return row[k]; }) / static_cast<float>(width);
    const float sq = kernel::laneSum<8>(width, [row, mean](int k) { return (row[k] - mean) * (row[k] - mean); });
    const float inv = 1.0f / std::sqrt(sq / static_cast<float>(width) + 1e-5f);
    for (int k = 0; k < width; ++k) row[k] = std::max((row[k] - mean) * inv * gamma[k] + beta[k], 0.0f);
  }
}

void GreedyNetwork::forward(const float* x, int n) {
  const float* in = x;
  int in_stride = static_cast<int>(o_.inputs);
  for (size_t i = 0; i < trunk_.size(); ++i) {
    apply(trunk_[i], in, in_stride, n, h_, false);
    normRelu(norms_[i], trunk_[i].out, trunk_[i].out_pad, n, h_.data());
    g_.swap(h_);
    in = g_.data();
    in_stride = trunk_[i].out_pad;
  }
  apply(a1_, in, in_stride, n, ha_, true);
  apply(a2_, ha_.data(), a1_.out_pad, n, q_, false);
  if (!o_.dueling) return;
  apply(v1_, in, in_stride, n, hv_, true);
  apply(v2_, hv_.data(), v1_.out_pad, n, v_, false);
  const int actions = a2_.out;
  for (int s = 0; s < n; ++s) {  // eq. 5: Q = V + A - mean(A)
    float* q = q_.data() + static_cast<size_t>(s) * a2_.out_pad;
    float sum = 0.0f;
    for (int k = 0; k < actions; ++k) sum += q[k];
    const float shift = v_[static_cast<size_t>(s) * v2_.out_pad] - sum / static_cast<float>(actions);
    for (int k = 0; k < actions; ++k) q[k] += shift;
  }
}

void GreedyNetwork::qValues(const float* x, int n, float* q) {
  forward(x, n);
  for (int s = 0; s < n; ++s)
    std::copy_n(q_.data() + static_cast<size_t>(s) * a2_.out_pad, a2_.out, q + static_cast<size_t>(s) * a2_.out);
}

int GreedyNetwork::greedyRow(int row) const {
  const float* q = q_.data() + static_cast<size_t>(row) * a2_.out_pad;
  return static_cast<int>(std::max_element(q, q + a2_.out) - q);  // the first maximum, as torch's argmax
}

std::vector<int> GreedyNetwork::greedy(const float* x, int n) {
  forward(x, n);
  std::vector<int> out(n);
  for (int s = 0; s < n; ++s) out[s] = greedyRow(s);
  return out;
}

int GreedyNetwork::greedy(const float* x) {
  forward(x, 1);
  return greedyRow(0);
}

}  // namespace fb
