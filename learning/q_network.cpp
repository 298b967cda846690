#include "learning/q_network.hpp"

namespace fb {

QNetworkImpl::QNetworkImpl(const QNetworkOptions& o) : o_(o) {
  namespace nn = torch::nn;
  trunk_ = nn::Sequential();
  int64_t in = o.inputs;
  for (int64_t i = 0; i < o.layers; ++i) {
    trunk_->push_back(nn::Linear(in, o.hidden));
    trunk_->push_back(nn::LayerNorm(nn::LayerNormOptions({o.hidden})));
    trunk_->push_back(nn::ReLU());
    in = o.hidden;
  }
  register_module("trunk", trunk_);
  auto head = [&](int64_t out) {
    return nn::Sequential(nn::Linear(o.hidden, o.head), nn::ReLU(), nn::Linear(o.head, out));
  };
  if (o.dueling) {
    value_ = register_module("value", head(1));
    advantage_ = register_module("advantage", head(o.actions));
  } else {
    advantage_ = register_module("q", head(o.actions));
  }
}

torch::Tensor QNetworkImpl::forward(const torch::Tensor& x) {
  const torch::Tensor f = trunk_->forward(x);
  const torch::Tensor a = advantage_->forward(f);
  if (!o_.dueling) return a;
  return value_->forward(f) + a - a.mean(1, /*keepdim=*/true);
}

int64_t parameterCount(QNetwork& net) {
  int64_t n = 0;
  for (const auto& p : net->parameters()) n += p.numel();
  return n;
}

void copyWeights(QNetwork& from, QNetwork& to) {
  torch::NoGradGuard g;
  auto src = from->parameters(), dst = to->parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  auto sb = from->buffers(), db = to->buffers();
  for (size_t i = 0; i < sb.size(); ++i) db[i].copy_(sb[i]);
}

void polyakUpdate(QNetwork& from, QNetwork& to, double tau) {
  torch::NoGradGuard g;
  auto src = from->parameters(), dst = to->parameters();
  for (size_t i = 0; i < src.size(); ++i) dst[i].mul_(1.0 - tau).add_(src[i], tau);
}

}  // namespace fb
