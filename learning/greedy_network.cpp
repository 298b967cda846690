#include "learning/greedy_network.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace fb {
namespace {

Eigen::VectorXf toVector(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return Eigen::Map<const Eigen::VectorXf>(c.data_ptr<float>(), c.numel());
}

template <class M>
M toMatrix(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(c.data_ptr<float>(), c.size(0), c.size(1));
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
  auto linear = [&](const std::string& k) { return Linear{toMatrix<Matrix>(at(k + ".weight")), toVector(at(k + ".bias"))}; };
  trunk_.clear();
  norms_.clear();
  for (int64_t i = 0; i < o_.layers; ++i) {  // trunk modules: Linear, LayerNorm, ReLU per layer
    trunk_.push_back(linear("trunk." + std::to_string(3 * i)));
    const std::string n = "trunk." + std::to_string(3 * i + 1);
    norms_.push_back({toVector(at(n + ".weight")), toVector(at(n + ".bias"))});
  }
  const std::string head = o_.dueling ? "advantage" : "q";
  a1_ = linear(head + ".0");
  a2_ = linear(head + ".2");
  if (o_.dueling) {
    v1_ = linear("value.0");
    v2_ = linear("value.2");
  }
}

void GreedyNetwork::affine(const Linear& l, const Columns& in, Columns& out) {
  out.noalias() = l.w * in;
  out.colwise() += l.b;
}

void GreedyNetwork::forward(const float* x, int n) {
  x_ = Eigen::Map<const Columns>(x, o_.inputs, n);  // row-major [n, inputs] = column-major [inputs, n]
  const Columns* in = &x_;
  for (size_t i = 0; i < trunk_.size(); ++i) {
    affine(trunk_[i], *in, h_);
    // LayerNorm over each sample (column): biased variance, eps 1e-5 as torch's default.
    const float width = static_cast<float>(h_.rows());
    for (Eigen::Index c = 0; c < h_.cols(); ++c) {
      auto col = h_.col(c);
      const float mean = col.sum() / width;
      col.array() -= mean;
      const float inv = 1.0f / std::sqrt(col.squaredNorm() / width + 1e-5f);
      col = ((col.array() * inv) * norms_[i].gamma.array() + norms_[i].beta.array()).cwiseMax(0.0f).matrix();
    }
    g_.swap(h_);
    in = &g_;
  }
  affine(a1_, *in, ha_);
  ha_ = ha_.cwiseMax(0.0f);
  affine(a2_, ha_, q_);
  if (!o_.dueling) return;
  affine(v1_, *in, hv_);
  hv_ = hv_.cwiseMax(0.0f);
  affine(v2_, hv_, v_);
  const Eigen::RowVectorXf mean = q_.colwise().mean();
  q_.rowwise() -= mean;
  q_.rowwise() += v_.row(0);
}

void GreedyNetwork::qValues(const float* x, int n, float* q) {
  forward(x, n);
  Eigen::Map<Columns>(q, o_.actions, n) = q_;
}

std::vector<int> GreedyNetwork::greedy(const float* x, int n) {
  forward(x, n);
  std::vector<int> out(n);
  for (int c = 0; c < n; ++c) {
    Eigen::Index best = 0;
    q_.col(c).maxCoeff(&best);
    out[c] = static_cast<int>(best);
  }
  return out;
}

}  // namespace fb
