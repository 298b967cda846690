// Learning benchmarks: one DQN update of the paper's network at batch 128 (forward, backward,
// Adam, Polyak), one batch-1 greedy decision, and prioritized replay sample + priority update.
#include <benchmark/benchmark.h>

#include <random>

#include "learning/dqn_agent.hpp"
#include "learning/greedy_network.hpp"
#include "learning/native_update.hpp"
#include "learning/runtime.hpp"

namespace {

std::unique_ptr<fb::ReplayBuffer> filledReplay(bool prioritized, int64_t n = 100000) {
  std::unique_ptr<fb::ReplayBuffer> r;
  if (prioritized) r = std::make_unique<fb::PrioritizedReplay>(n, 108, 0.6);
  else r = std::make_unique<fb::UniformReplay>(n, 108);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> o(108), p(108);
  for (int64_t i = 0; i < n; ++i) {
    for (auto& v : o) v = u(rng);
    for (auto& v : p) v = u(rng);
    r->add(o.data(), static_cast<int>(i % 40), u(rng), p.data(), i % 50 == 0);
  }
  return r;
}

// BM_DqnUpdate is the hand-written update the trainer runs (Arg: its threads, OpenBLAS on one);
// BM_DqnUpdateOneDnn the same with oneDNN's products (train_leader --gemm onednn);
// BM_DqnUpdateTorch the LibTorch autograd path it replaced (Arg: OpenBLAS threads), same batches.
// Their FLOPs counter is the rate of the update's matrix products (NativeUpdate::productFlops per
// update), to be read against one core's BM_FmaPeak (bench_machine.cpp).
void dqnUpdate(benchmark::State& state, fb::Learner learner, fb::Gemm gemm = fb::Gemm::kOpenBlas) {
  const int threads = static_cast<int>(state.range(0));
  fb::setBlasThreads(learner == fb::Learner::kTorch ? threads : 1);
  fb::AgentSettings s;
  s.learner = learner;
  s.update_threads = threads;
  s.gemm = gemm;
  const fb::QNetworkOptions net;
  constexpr int kBatch = 128;
  fb::DqnAgent agent(net, s);
  auto replay = filledReplay(true, 20000);
  std::mt19937_64 rng(2);
  for (auto _ : state) {
    fb::ReplayBatch b = replay->sample(kBatch, rng, 0.4);
    fb::UpdateStats st = agent.update(b);
    replay->updatePriorities(b.indices, st.td_abs);
    benchmark::DoNotOptimize(st.loss);
  }
  state.SetItemsProcessed(state.iterations());
  // The rate of the update's matrix products (the same for every path), beside BM_FmaPeak's.
  const double flops = fb::NativeUpdate::productFlops(net, kBatch, s.double_dqn);
  state.counters["FLOPs"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
  fb::setBlasThreads(1);
}
void BM_DqnUpdate(benchmark::State& state) { dqnUpdate(state, fb::Learner::kNative); }
void BM_DqnUpdateOneDnn(benchmark::State& state) { dqnUpdate(state, fb::Learner::kNative, fb::Gemm::kOneDnn); }
void BM_DqnUpdateTorch(benchmark::State& state) { dqnUpdate(state, fb::Learner::kTorch); }
BENCHMARK(BM_DqnUpdate)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_DqnUpdateOneDnn)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_DqnUpdateTorch)->Arg(1)->Arg(2)->ArgName("blas_threads")->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// Acting: the LibTorch-free forward (GreedyNetwork, what the dqn controller and the trainer's
// actor use) beside the LibTorch path it replaced, in the same run; batch 1 is a controller's
// decision, batch 12 a step of the trainer's twelve environments.
void BM_DqnAct(benchmark::State& state) {
  fb::QNetwork net(fb::QNetworkOptions{});
  fb::GreedyNetwork fast(net);
  std::vector<float> x(108, 0.3f);
  for (auto _ : state) benchmark::DoNotOptimize(fast.greedy(x.data()));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnAct)->Unit(benchmark::kMicrosecond);

void BM_DqnActTorch(benchmark::State& state) {
  fb::QNetwork net(fb::QNetworkOptions{});
  torch::Tensor x = torch::rand({1, 108});
  for (auto _ : state) benchmark::DoNotOptimize(fb::greedyActions(net, x));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnActTorch)->Unit(benchmark::kMicrosecond);

void BM_DqnAct12(benchmark::State& state) {
  fb::QNetwork net(fb::QNetworkOptions{});
  fb::GreedyNetwork fast(net);
  std::vector<float> x(12 * 108, 0.3f);
  for (auto _ : state) benchmark::DoNotOptimize(fast.greedy(x.data(), 12));
  state.SetItemsProcessed(state.iterations() * 12);
}
BENCHMARK(BM_DqnAct12)->Unit(benchmark::kMicrosecond);

void BM_DqnAct12Torch(benchmark::State& state) {
  fb::QNetwork net(fb::QNetworkOptions{});
  torch::Tensor x = torch::rand({12, 108});
  for (auto _ : state) benchmark::DoNotOptimize(fb::greedyActions(net, x));
  state.SetItemsProcessed(state.iterations() * 12);
}
BENCHMARK(BM_DqnAct12Torch)->Unit(benchmark::kMicrosecond);

// The trainer's actor takes the online network's weights after every learning step: packing them
// for the forward pass, beside copying them into a second LibTorch network as before.
void BM_ActorRefresh(benchmark::State& state) {
  fb::QNetwork online(fb::QNetworkOptions{});
  fb::GreedyNetwork actor(online);
  for (auto _ : state) actor.load(online);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ActorRefresh)->Unit(benchmark::kMicrosecond);

void BM_ActorRefreshTorch(benchmark::State& state) {
  fb::QNetwork online(fb::QNetworkOptions{}), actor(fb::QNetworkOptions{});
  for (auto _ : state) fb::copyWeights(online, actor);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ActorRefreshTorch)->Unit(benchmark::kMicrosecond);

void BM_ReplaySampleAndUpdate(benchmark::State& state) {
  auto replay = filledReplay(state.range(0) == 1);
  std::mt19937_64 rng(3);
  std::vector<float> td(128, 0.5f);
  for (auto _ : state) {
    fb::ReplayBatch b = replay->sample(128, rng, 0.4);
    replay->updatePriorities(b.indices, td);
    benchmark::DoNotOptimize(b.obs.data_ptr());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReplaySampleAndUpdate)->Arg(1)->Arg(0)->ArgName("prioritized")->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  fb::configureTorchRuntime();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
