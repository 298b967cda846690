// The hand-written update (learning/native_update.hpp) against LibTorch's autograd and Adam, its
// oracle: from the same weights and batches, the same losses, TD errors, gradient norms,
// weights, target weights and Adam moments, for every switch that changes the update.
#include <gtest/gtest.h>

#include <random>

#include "learning/dqn_agent.hpp"
#include "learning/native_update.hpp"

namespace fb {
namespace {

ReplayBatch randomBatch(int rows, const QNetworkOptions& o, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto fill = [&](std::vector<int64_t> shape, float lo, float hi) {
    torch::Tensor t = torch::empty(shape);
    for (float* p = t.data_ptr<float>(); p < t.data_ptr<float>() + t.numel(); ++p) *p = lo + (hi - lo) * (u(rng) + 1) / 2;
    return t;
  };
  ReplayBatch b;
  b.obs = fill({rows, o.inputs}, -2, 2);
  b.next_obs = fill({rows, o.inputs}, -2, 2);
  b.actions = torch::empty({rows, 1}, torch::kInt64);
  for (int i = 0; i < rows; ++i) b.actions[i][0] = static_cast<int64_t>(rng() % o.actions);
  b.rewards = fill({rows}, -20, 50);  // the paper's bonuses: TD errors beyond the Huber threshold
  b.terminated = torch::zeros({rows});
  for (int i = 0; i < rows; i += 5) b.terminated[i] = 1.0f;
  b.weights = fill({rows}, 0.2f, 1.0f);
  b.steps = torch::empty({rows});
  for (int i = 0; i < rows; ++i) b.steps[i] = static_cast<float>(1 + i % 3);
  return b;
}

/// Largest |a - b| / (scale + |b|) over two lists of tensors of the same shapes.
double worst(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b, double scale) {
  double w = 0;
  for (size_t i = 0; i < a.size(); ++i)
    w = std::max(w, ((a[i] - b[i]).abs() / (b[i].abs() + scale)).max().item<double>());
  return w;
}

std::vector<torch::Tensor> moments(DqnAgent& agent, bool second) {
  std::vector<torch::Tensor> out;
  for (const auto& p : agent.online()->parameters()) {
    auto& st = static_cast<torch::optim::AdamParamState&>(
        *agent.optimizer().state().at(c10::guts::to_string(p.unsafeGetTensorImpl())));
    out.push_back(second ? st.exp_avg_sq() : st.exp_avg());
  }
  return out;
}

struct Case {
  const char* name;
  bool dueling, double_dqn, n_step;
  double huber_delta, grad_clip;
  int threads = 1;
  bool paper_size = false;  ///< the shipped network (108 inputs, 256 wide, 40 actions), batch 128
  Gemm gemm = Gemm::kOpenBlas;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class NativeUpdateMatchesTorch : public ::testing::TestWithParam<Case> {};

TEST_P(NativeUpdateMatchesTorch, OverTenUpdates) {
  const Case c = GetParam();
  QNetworkOptions o;
  o.inputs = 24, o.hidden = 44, o.layers = 3, o.head = 30, o.actions = 7, o.dueling = c.dueling;  // widths off the vector lanes
  if (c.paper_size) o = QNetworkOptions{};
  AgentSettings s;
  s.double_dqn = c.double_dqn, s.n_step = c.n_step, s.huber_delta = c.huber_delta, s.grad_clip = c.grad_clip;
  s.gamma = 0.97, s.lr = 1e-3, s.tau = 0.05;
  s.update_threads = c.threads;
  s.gemm = c.gemm;
  AgentSettings st = s;
  st.learner = Learner::kTorch;
  torch::manual_seed(7);
  DqnAgent native(o, s);
  DqnAgent reference(o, st);
  copyWeights(native.online(), reference.online());
  copyWeights(native.target(), reference.target());
  {  // targets apart from the online network, so that double DQN's argmax matters
    torch::NoGradGuard g;
    for (auto& p : native.target()->parameters()) p.add_(0.3 * torch::randn_like(p));
  }
  copyWeights(native.target(), reference.target());
  std::mt19937 rng(11);
  int clipped = 0;
  for (int k = 0; k < 10; ++k) {
    const ReplayBatch b = randomBatch(c.paper_size ? 128 : 64, o, rng);
    const UpdateStats a = native.update(b), r = reference.update(b);
    EXPECT_NEAR(a.loss, r.loss, 1e-4 * std::abs(r.loss)) << "update " << k;
    EXPECT_NEAR(a.mean_q, r.mean_q, 1e-4 * (1 + std::abs(r.mean_q))) << "update " << k;
    EXPECT_NEAR(a.grad_norm, r.grad_norm, 1e-4 * r.grad_norm) << "update " << k;
    ASSERT_EQ(a.td_abs.size(), r.td_abs.size());
    for (size_t i = 0; i < a.td_abs.size(); ++i) EXPECT_NEAR(a.td_abs[i], r.td_abs[i], 1e-4 * (1 + r.td_abs[i])) << i;
    clipped += r.grad_norm > c.grad_clip;
  }
  if (c.paper_size) {
    // At this width some sample's pre-activation lies within rounding of a ReLU's kink, so one
    // hidden unit's gradient differs and Adam, which normalises, moves its weights apart by a
    // fraction of a step. Everything else agrees to rounding.
    double moved = 0, far = 0, total = 0;
    const auto a = native.online()->parameters(), r = reference.online()->parameters();
    for (size_t i = 0; i < a.size(); ++i) {
      const torch::Tensor d = (a[i] - r[i]).abs();
      moved = std::max(moved, d.max().item<double>());
      far += (d > 1e-5).sum().item<double>(), total += static_cast<double>(d.numel());
    }
    EXPECT_LT(moved, 0.2 * s.lr);
    EXPECT_LT(far / total, 1e-3);
    const torch::Tensor x = torch::randn({64, o.inputs});
    torch::NoGradGuard g;
    const torch::Tensor qa = native.online()->forward(x), qr = reference.online()->forward(x);
    EXPECT_LT(((qa - qr).abs() / (qr.abs() + 1e-2)).max().item<double>(), 1e-3);
    return;
  }
  EXPECT_LT(worst(native.online()->parameters(), reference.online()->parameters(), 1e-2), 1e-4);
  EXPECT_LT(worst(native.target()->parameters(), reference.target()->parameters(), 1e-2), 1e-4);
  EXPECT_LT(worst(moments(native, false), moments(reference, false), 1e-3), 1e-4);
  EXPECT_LT(worst(moments(native, true), moments(reference, true), 1e-6), 1e-4);
  if (c.grad_clip < 1) {
    EXPECT_EQ(clipped, 10) << "the case meant to clip every update did not";
  }
}

INSTANTIATE_TEST_SUITE_P(Switches, NativeUpdateMatchesTorch,
                         ::testing::Values(Case{"paper", true, true, false, 1.0, 10.0},
                                           Case{"plain_max", true, false, false, 1.0, 10.0},
                                           Case{"single_head", false, true, false, 1.0, 10.0},
                                           Case{"nstep_huber2", true, true, true, 2.0, 10.0},
                                           Case{"clipped", true, true, false, 1.0, 0.05},
                                           Case{"paper_two_threads", true, true, false, 1.0, 10.0, 2},
                                           Case{"paper_network", true, true, false, 1.0, 10.0, 2, true},
                                           Case{"onednn_paper", true, true, false, 1.0, 10.0, 1, false, Gemm::kOneDnn},
                                           Case{"onednn_nstep_huber2", true, true, true, 2.0, 10.0, 2, false, Gemm::kOneDnn},
                                           Case{"onednn_clipped", true, true, false, 1.0, 0.05, 1, false, Gemm::kOneDnn},
                                           Case{"onednn_paper_network", true, true, false, 1.0, 10.0, 2, true, Gemm::kOneDnn}),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

class NativeUpdateThreads : public ::testing::TestWithParam<Gemm> {};

TEST_P(NativeUpdateThreads, TwoThreadsGiveTheOneThreadUpdateBitForBit) {
  QNetworkOptions o;
  o.inputs = 16, o.hidden = 32, o.layers = 2, o.head = 16, o.actions = 6;
  AgentSettings s1;
  s1.gemm = GetParam();
  AgentSettings s2 = s1;
  s2.update_threads = 2;
  torch::manual_seed(9);
  DqnAgent one(o, s1), two(o, s2);
  copyWeights(one.online(), two.online());
  copyWeights(one.target(), two.target());
  std::mt19937 rng(4);
  for (int k = 0; k < 5; ++k) {
    const ReplayBatch b = randomBatch(k == 4 ? 1 : 33, o, rng);  // odd rows; one row leaves part 0 empty
    const UpdateStats a = one.update(b), c = two.update(b);
    EXPECT_EQ(a.loss, c.loss);
    EXPECT_EQ(a.grad_norm, c.grad_norm);
    EXPECT_EQ(a.td_abs, c.td_abs);
  }
  const auto pa = one.online()->parameters(), pc = two.online()->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pc[i])) << i;
  const auto ta = one.target()->parameters(), tc = two.target()->parameters();
  for (size_t i = 0; i < ta.size(); ++i) EXPECT_TRUE(torch::equal(ta[i], tc[i])) << i;
}

INSTANTIATE_TEST_SUITE_P(Gemms, NativeUpdateThreads, ::testing::Values(Gemm::kOpenBlas, Gemm::kOneDnn),
                         [](const ::testing::TestParamInfo<Gemm>& i) { return gemmName(i.param); });

TEST(NativeUpdate, TheTwoGemmsGiveTheSameUpdateToRounding) {
  // Only the products' summation order differs: one update from the same weights and batch.
  QNetworkOptions o;
  AgentSettings sb, sd;
  sd.gemm = Gemm::kOneDnn;
  torch::manual_seed(12);
  DqnAgent blas(o, sb), dnnl(o, sd);
  copyWeights(blas.online(), dnnl.online());
  copyWeights(blas.target(), dnnl.target());
  std::mt19937 rng(8);
  const ReplayBatch b = randomBatch(128, o, rng);
  const UpdateStats a = blas.update(b), c = dnnl.update(b);
  EXPECT_NEAR(a.loss, c.loss, 1e-5 * a.loss);
  EXPECT_NEAR(a.grad_norm, c.grad_norm, 1e-5 * a.grad_norm);
  EXPECT_NE(a.grad_norm, 0.0);
  EXPECT_LT(worst(blas.target()->parameters(), dnnl.target()->parameters(), 1e-2), 1e-5);
}

TEST(NativeUpdate, ProductFlopsCountEveryLinearLayer) {
  // The paper's network at batch 128 with double DQN, counted by hand: 229,504 multiply-adds per
  // row's forward pass; 384 rows forward (online over the batch and its next states, target over
  // the next states) and 128 rows backward (weight gradients, and input gradients but into the
  // observations' 108 x 256): 2 x (384 x 229,504 + 128 x (2 x 229,504 - 27,648)).
  EXPECT_EQ(NativeUpdate::productFlops(QNetworkOptions{}, 128, true), 286687232.0);
  // Other shapes against the weights of the network itself: every weight matrix is one product
  // per forward row and two per backward row, the first layer's input gradient left out.
  for (const bool dueling : {true, false}) {
    for (const bool double_dqn : {true, false}) {
      QNetworkOptions o;
      o.inputs = 12, o.hidden = 24, o.layers = 2, o.head = 10, o.actions = 5, o.dueling = dueling;
      QNetwork net(o);
      double row = 0.0, first = 0.0;
      for (const auto& p : net->named_parameters()) {
        if (p.value().dim() != 2) continue;
        if (first == 0.0) first = static_cast<double>(p.value().numel());
        row += static_cast<double>(p.value().numel());
      }
      EXPECT_EQ(first, 12.0 * 24.0);
      const double rows = double_dqn ? 3.0 * 16 : 2.0 * 16;
      EXPECT_EQ(NativeUpdate::productFlops(o, 16, double_dqn), 2.0 * (rows * row + 16 * (2.0 * row - first)))
          << dueling << double_dqn;
    }
  }
}

TEST(NativeUpdate, CheckpointedAdamStateResumesEitherPath) {
  // Adam's moments and step live in torch's optimizer state: a saved optimizer continues on the
  // other path exactly as on its own.
  QNetworkOptions o;
  o.inputs = 8, o.hidden = 16, o.layers = 2, o.head = 8, o.actions = 4;
  AgentSettings s;
  torch::manual_seed(3);
  DqnAgent first(o, s);
  std::mt19937 rng(5);
  for (int k = 0; k < 3; ++k) first.update(randomBatch(16, o, rng));
  torch::serialize::OutputArchive out;
  first.optimizer().save(out);
  std::stringstream buf;
  out.save_to(buf);
  AgentSettings st = s;
  st.learner = Learner::kTorch;
  DqnAgent resumed(o, st);
  copyWeights(first.online(), resumed.online());
  copyWeights(first.target(), resumed.target());
  torch::serialize::InputArchive in;
  in.load_from(buf);
  resumed.optimizer().load(in);
  const ReplayBatch b = randomBatch(16, o, rng);
  first.update(b);
  resumed.update(b);
  EXPECT_LT(worst(first.online()->parameters(), resumed.online()->parameters(), 1e-2), 1e-4);
  const torch::Tensor p = first.online()->parameters().front();
  EXPECT_EQ(static_cast<torch::optim::AdamParamState&>(
                *first.optimizer().state().at(c10::guts::to_string(p.unsafeGetTensorImpl())))
                .step(),
            4);
}

}  // namespace
}  // namespace fb
