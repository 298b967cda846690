#include "learning/native_update.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>

#include "learning/dqn_agent.hpp"
#include "learning/gemm.hpp"
#include "learning/update_kernels.hpp"

namespace fb {
namespace {

float* data(const torch::Tensor& t) { return t.data_ptr<float>(); }

/// y[rows, out] = x[rows, in] W^T + b.
void linearForward(Gemm g, const float* w, const float* b, int in, int out, const float* x, int rows, float* y) {
  for (int r = 0; r < rows; ++r) std::copy(b, b + out, y + static_cast<size_t>(r) * out);
  sgemm(g, false, true, rows, out, in, 1.0f, x, in, w, in, 1.0f, y, out);
}

void relu(std::vector<float>& v) {
  for (float& x : v) x = std::max(x, 0.0f);
}

/// Zeroes the gradient g where the layer's ReLU output h was 0.
void reluBackward(const std::vector<float>& h, std::vector<float>& g) {
  for (size_t k = 0; k < g.size(); ++k)
    if (h[k] <= 0.0f) g[k] = 0.0f;
}

}  // namespace

NativeUpdate::Net NativeUpdate::bind(QNetwork& net, std::vector<std::vector<float>>* grads) const {
  struct Param {
    float *value, *grad;
    int64_t size;
  };
  std::map<std::string, Param> p;
  const auto named = net->named_parameters();
  if (grads) grads->resize(named.size());
  for (size_t i = 0; i < named.size(); ++i) {
    const torch::Tensor& t = named[i].value();
    if (!t.is_contiguous() || t.scalar_type() != torch::kFloat32) throw std::logic_error("native update: fp32 parameters only");
    float* g = nullptr;
    if (grads) {
      (*grads)[i].resize(static_cast<size_t>(t.numel()));
      g = (*grads)[i].data();
    }
    p[named[i].key()] = {data(t), g, t.numel()};
  }
  auto at = [&](const std::string& k) {
    const auto it = p.find(k);
    if (it == p.end()) throw std::invalid_argument("Q-network without parameter " + k);
    return it->second;
  };
  auto linear = [&](const std::string& k, int in, int out) {
    const Param w = at(k + ".weight"), b = at(k + ".bias");
    if (w.size != int64_t{in} * out)
      throw std::invalid_argument("native update: " + k + " is not " + std::to_string(out) + " x " + std::to_string(in));
    Linear l;
    l.w = w.value, l.gw = w.grad, l.b = b.value, l.gb = b.grad;
    l.in = in, l.out = out;
    return l;
  };
  Net n;
  const int hidden = static_cast<int>(o_.hidden), head = static_cast<int>(o_.head);
  for (int64_t i = 0; i < o_.layers; ++i) {
    n.trunk.push_back(linear("trunk." + std::to_string(3 * i), i == 0 ? static_cast<int>(o_.inputs) : hidden, hidden));
    const std::string k = "trunk." + std::to_string(3 * i + 1);
    const Param gamma = at(k + ".weight"), beta = at(k + ".bias");
    n.norms.push_back({gamma.value, beta.value, gamma.grad, beta.grad});
  }
  const std::string adv = o_.dueling ? "advantage" : "q";
  n.a1 = linear(adv + ".0", hidden, head);
  n.a2 = linear(adv + ".2", head, static_cast<int>(o_.actions));
  if (o_.dueling) {
    n.v1 = linear("value.0", hidden, head);
    n.v2 = linear("value.2", head, 1);
  }
  return n;
}

void NativeUpdate::forward(const Net& n, const float* x, int rows, Cache& c) const {
  const size_t layers = n.trunk.size();
  c.xhat.resize(layers), c.rstd.resize(layers), c.h.resize(layers);
  for (size_t l = 0; l < layers; ++l) {
    const Linear& lin = n.trunk[l];
    const int width = lin.out;
    std::vector<float>& h = c.h[l];
    h.resize(static_cast<size_t>(rows) * width);
    c.xhat[l].resize(h.size()), c.rstd[l].resize(rows);
    linearForward(gemm_, lin.w, lin.b, lin.in, width, l == 0 ? x : c.h[l - 1].data(), rows, h.data());
    kernel::layerNormRelu(rows, width, h.data(), c.xhat[l].data(), c.rstd[l].data(), n.norms[l].gamma,
                          n.norms[l].beta);
  }
  const float* f = c.h.back().data();
  const int actions = n.a2.out;
  c.a1.resize(static_cast<size_t>(rows) * n.a1.out);
  linearForward(gemm_, n.a1.w, n.a1.b, n.a1.in, n.a1.out, f, rows, c.a1.data());
  relu(c.a1);
  c.adv.resize(static_cast<size_t>(rows) * actions);
  linearForward(gemm_, n.a2.w, n.a2.b, n.a2.in, actions, c.a1.data(), rows, c.adv.data());
  c.q = c.adv;
  if (!o_.dueling) return;
  c.v1.resize(static_cast<size_t>(rows) * n.v1.out);
  linearForward(gemm_, n.v1.w, n.v1.b, n.v1.in, n.v1.out, f, rows, c.v1.data());
  relu(c.v1);
  c.value.resize(rows);
  linearForward(gemm_, n.v2.w, n.v2.b, n.v2.in, 1, c.v1.data(), rows, c.value.data());
  for (int r = 0; r < rows; ++r) {  // eq. 5: Q = V + A - mean(A)
    float* q = c.q.data() + static_cast<size_t>(r) * actions;
    float sum = 0.0f;
    for (int k = 0; k < actions; ++k) sum += q[k];
    const float mean = sum / static_cast<float>(actions);
    for (int k = 0; k < actions; ++k) q[k] = c.value[r] + q[k] - mean;
  }
}

void NativeUpdate::lossGradient(const AgentSettings& s, const ReplayBatch& b, Shard& sh, UpdateStats& st) const {
  const int batch = static_cast<int>(b.obs.size(0)), actions = static_cast<int>(o_.actions);
  const int64_t* a = b.actions.data_ptr<int64_t>();
  const float *r = data(b.rewards), *term = data(b.terminated), *w = data(b.weights);
  const float* steps = s.n_step ? data(b.steps) : nullptr;
  const float delta = static_cast<float>(s.huber_delta), gamma = static_cast<float>(s.gamma);
  sh.g.resize(sh.end - sh.begin);
  sh.loss = sh.q_sum = 0.0;
  for (int i = sh.begin; i < sh.end; ++i) {
    const float disc = steps ? std::pow(gamma, steps[i]) : gamma;
    const float target = r[i] + disc * (1.0f - term[i]) * sh.next_q[i - sh.begin];
    const float q = sh.online.q[static_cast<size_t>(i - sh.begin) * actions + a[i]];
    const float d = q - target, ad = std::abs(d);
    const bool quadratic = delta == 1.0f ? ad < 1.0f : ad <= delta;  // smooth_l1 / huber_loss
    sh.loss += w[i] * (quadratic ? 0.5f * d * d : delta * (ad - 0.5f * delta));
    sh.g[i - sh.begin] = w[i] * (quadratic ? d : std::copysign(delta, d)) / static_cast<float>(batch);
    st.td_abs[i] = std::abs(target - q);
    sh.q_sum += q;
  }
}

namespace {

/// gw = dy^T x, gb = column sums of dy; dx = dy W (+ dx when accumulate) unless dx is null.
void linearBackward(Gemm g, const float* w, float* gw, float* gb, int in, int out, const float* x, const float* dy,
                    int rows, float* dx, bool accumulate) {
  sgemm(g, true, false, out, in, rows, 1.0f, dy, out, x, in, 0.0f, gw, in);
  kernel::columnSums(rows, out, dy, gb);
  if (dx) sgemm(g, false, false, rows, in, out, 1.0f, dy, out, w, in, accumulate ? 1.0f : 0.0f, dx, in);
}

}  // namespace

void NativeUpdate::backward(const Net& n, const float* x, int rows, const int64_t* actions, Shard& sh) const {
  const int na = n.a2.out, head = n.a1.out, width = n.trunk.back().out;
  const Cache& c = sh.online;
  sh.dq.assign(static_cast<size_t>(rows) * na, 0.0f);  // dL/dA (eq. 5's mean spreads -g / actions)
  for (int i = 0; i < rows; ++i) {
    float* d = sh.dq.data() + static_cast<size_t>(i) * na;
    if (o_.dueling) std::fill(d, d + na, -sh.g[i] / static_cast<float>(na));
    d[actions[i]] += sh.g[i];
  }
  sh.da1.resize(static_cast<size_t>(rows) * head);
  sh.dh.resize(static_cast<size_t>(rows) * width);
  linearBackward(gemm_, n.a2.w, n.a2.gw, n.a2.gb, head, na, c.a1.data(), sh.dq.data(), rows, sh.da1.data(), false);
  reluBackward(c.a1, sh.da1);
  linearBackward(gemm_, n.a1.w, n.a1.gw, n.a1.gb, width, head, c.h.back().data(), sh.da1.data(), rows, sh.dh.data(), false);
  if (o_.dueling) {  // dL/dV = g
    sh.dv1.resize(sh.da1.size());
    linearBackward(gemm_, n.v2.w, n.v2.gw, n.v2.gb, head, 1, c.v1.data(), sh.g.data(), rows, sh.dv1.data(), false);
    reluBackward(c.v1, sh.dv1);
    linearBackward(gemm_, n.v1.w, n.v1.gw, n.v1.gb, width, head, c.h.back().data(), sh.dv1.data(), rows, sh.dh.data(), true);
  }
  for (size_t l = n.trunk.size(); l-- > 0;) {
    const Linear& lin = n.trunk[l];
    const Norm& m = n.norms[l];
    const int wl = lin.out;
    sh.dz.resize(static_cast<size_t>(rows) * wl);
    kernel::layerNormReluBackward(rows, wl, c.h[l].data(), c.xhat[l].data(), c.rstd[l].data(), m.gamma, sh.dh.data(),
                                  sh.dz.data(), m.ggamma, m.gbeta);
    const float* in = l == 0 ? x : c.h[l - 1].data();
    if (l > 0) sh.dh.resize(static_cast<size_t>(rows) * lin.in);
    linearBackward(gemm_, lin.w, lin.gw, lin.gb, lin.in, wl, in, sh.dz.data(), rows, l > 0 ? sh.dh.data() : nullptr, false);
  }
}

void NativeUpdate::forEachPart(const std::function<void(int)>& f) {
  if (!helper_) {
    for (int k = 0; k < kParts; ++k) f(k);
    return;
  }
  helper_->post([&f] {
    for (int k = 1; k < kParts; ++k) f(k);
  });
  std::exception_ptr error;
  try {
    f(0);
  } catch (...) {
    error = std::current_exception();  // the helper still uses f: wait for it first
  }
  helper_->wait();
  if (error) std::rethrow_exception(error);
}

void NativeUpdate::shardPass(const AgentSettings& s, const ReplayBatch& b, const Net& on, const Net& tg, Shard& sh,
                             UpdateStats& st) const {
  const int rows = sh.end - sh.begin, actions = static_cast<int>(o_.actions), in = static_cast<int>(o_.inputs);
  if (rows == 0) {  // a batch smaller than the parts: this part's gradient is 0
    for (auto& g : sh.grads) std::fill(g.begin(), g.end(), 0.0f);
    return;
  }
  const float* obs = data(b.obs) + static_cast<size_t>(sh.begin) * in;
  const float* next = data(b.next_obs) + static_cast<size_t>(sh.begin) * in;
  if (s.double_dqn) {  // one pass of the online network over the rows and their next states
    sh.x2.resize(static_cast<size_t>(2) * rows * in);
    std::copy(obs, obs + static_cast<size_t>(rows) * in, sh.x2.begin());
    std::copy(next, next + static_cast<size_t>(rows) * in, sh.x2.begin() + static_cast<size_t>(rows) * in);
    forward(on, sh.x2.data(), 2 * rows, sh.online);
  } else {
    forward(on, obs, rows, sh.online);
  }
  forward(tg, next, rows, sh.target);
  sh.next_q.resize(rows);
  for (int i = 0; i < rows; ++i) {
    const float* tq = sh.target.q.data() + static_cast<size_t>(i) * actions;
    if (s.double_dqn) {
      const float* oq = sh.online.q.data() + static_cast<size_t>(rows + i) * actions;
      sh.next_q[i] = tq[std::max_element(oq, oq + actions) - oq];  // the first maximum, as argmax
    } else {
      sh.next_q[i] = *std::max_element(tq, tq + actions);
    }
  }
  lossGradient(s, b, sh, st);
  backward(on, obs, rows, b.actions.data_ptr<int64_t>() + sh.begin, sh);
}

double NativeUpdate::productFlops(const QNetworkOptions& o, int batch, bool double_dqn) {
  const double in = static_cast<double>(o.inputs), h = static_cast<double>(o.hidden);
  const double head = static_cast<double>(o.head), actions = static_cast<double>(o.actions);
  const double first = in * h, trunk = first + static_cast<double>(o.layers - 1) * h * h;
  const double heads = o.dueling ? 2.0 * h * head + head * (actions + 1.0) : h * head + head * actions;
  const double row = trunk + heads;  // multiply-adds of one row's forward pass
  const double forward_rows = (double_dqn ? 2.0 : 1.0) * batch + batch;
  return 2.0 * (forward_rows * row + batch * (2.0 * row - first));
}

/// Elements [k n / parts, (k + 1) n / parts) of an array of n: part k's share of a parameter.
std::pair<size_t, size_t> NativeUpdate::share(size_t n, int k) { return {n * k / kParts, n * (k + 1) / kParts}; }

double NativeUpdate::sumGradients() {
  // Part k adds every shard's gradient into shard 0's over its share of each parameter.
  std::array<double, kParts> sq{};
  forEachPart([&](int k) {
    for (size_t i = 0; i < shards_[0].grads.size(); ++i) {
      auto [lo, hi] = share(shards_[0].grads[i].size(), k);
      float* g = shards_[0].grads[i].data();
      for (int s = 1; s < kParts; ++s) kernel::addTo(hi - lo, shards_[s].grads[i].data() + lo, g + lo);
      sq[k] += kernel::squaredNorm(g + lo, hi - lo);
    }
  });
  double total = 0.0;
  for (double v : sq) total += v;
  return std::sqrt(total);
}

void NativeUpdate::adamAndPolyak(QNetwork& online, QNetwork& target, torch::optim::Adam& optim, double tau,
                                 float scale) {
  const auto& opt = static_cast<const torch::optim::AdamOptions&>(optim.param_groups().at(0).options());
  if (opt.amsgrad() || opt.weight_decay() != 0.0) throw std::logic_error("native update: plain Adam only");
  const auto [beta1, beta2] = opt.betas();
  const auto params = online->parameters(), targets = target->parameters();
  kernel::AdamStep a;
  a.beta1 = static_cast<float>(beta1), a.one_minus_beta1 = static_cast<float>(1.0 - beta1);
  a.beta2 = static_cast<float>(beta2), a.one_minus_beta2 = static_cast<float>(1.0 - beta2);
  a.eps = static_cast<float>(opt.eps());
  a.keep = static_cast<float>(1.0 - tau), a.take = static_cast<float>(tau);
  a.scale = scale;
  std::vector<kernel::AdamStep> steps(params.size(), a);
  std::vector<std::array<float*, 4>> arrays(params.size());  // weight, first and second moment, target
  for (size_t i = 0; i < params.size(); ++i) {
    const torch::Tensor& p = params[i];
    auto& slot = optim.state()[c10::guts::to_string(p.unsafeGetTensorImpl())];
    if (!slot) {  // torch's Adam creates its state on the first step, zeros
      auto st = std::make_unique<torch::optim::AdamParamState>();
      st->exp_avg(torch::zeros_like(p)), st->exp_avg_sq(torch::zeros_like(p));
      slot = std::move(st);
    }
    auto& st = static_cast<torch::optim::AdamParamState&>(*slot);
    st.step(st.step() + 1);
    const double t = static_cast<double>(st.step());
    steps[i].step = static_cast<float>(-opt.lr() / (1.0 - std::pow(beta1, t)));
    steps[i].root_bc2 = static_cast<float>(std::sqrt(1.0 - std::pow(beta2, t)));
    arrays[i] = {data(p), data(st.exp_avg()), data(st.exp_avg_sq()), data(targets[i])};
  }
  forEachPart([&](int k) {
    for (size_t i = 0; i < params.size(); ++i) {
      auto [lo, hi] = share(shards_[0].grads[i].size(), k);
      const auto& x = arrays[i];
      kernel::adamPolyak(steps[i], hi - lo, shards_[0].grads[i].data() + lo, x[0] + lo, x[1] + lo, x[2] + lo,
                         x[3] + lo);
    }
  });
}

UpdateStats NativeUpdate::update(QNetwork& online, QNetwork& target, torch::optim::Adam& optim, const AgentSettings& s,
                                 const ReplayBatch& b) {
  torch::NoGradGuard no_grad;
  const int rows = static_cast<int>(b.obs.size(0));
  UpdateStats st;
  st.td_abs.resize(rows);
  std::array<Net, kParts> on;
  for (int k = 0; k < kParts; ++k) {
    shards_[k].begin = rows * k / kParts, shards_[k].end = rows * (k + 1) / kParts;
    on[k] = bind(online, &shards_[k].grads);
  }
  const Net tg = bind(target, nullptr);
  forEachPart([&](int k) { shardPass(s, b, on[k], tg, shards_[k], st); });
  double loss = 0.0, q_sum = 0.0;
  for (const Shard& sh : shards_) loss += sh.loss, q_sum += sh.q_sum;
  st.loss = loss / rows;
  st.mean_q = q_sum / rows;
  st.grad_norm = sumGradients();
  const double clip = s.grad_clip / (st.grad_norm + 1e-6);  // as torch's clip_grad_norm_
  adamAndPolyak(online, target, optim, s.tau, clip < 1.0 ? static_cast<float>(clip) : 1.0f);
  return st;
}

}  // namespace fb
