// What the machine itself allows, beside the learning benchmarks that depend on it:
// - BM_FmaPeak: one core's fp32 fused multiply-add rate, with 256-bit (AVX2) and 512-bit
//   (AVX-512) vectors: the ceiling of any matrix product on that core. BM_DqnUpdate reports its
//   products' rate against it (its FLOPs counter).
// - BM_CoreRoundTrip: a cache line passed from one core to the other and back. The two-thread
//   update hands its gradients and weights between the cores three times per update, so its
//   speed moves with this figure (a virtual machine's cores can sit near or far from each other).
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <thread>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace {

#if defined(__x86_64__)
constexpr int kChains = 12;        // independent accumulators: more than FMA latency x ports
constexpr long kRounds = 100000;   // per benchmark iteration: 1.2 million vector FMAs
volatile float fma_a = 1.0000001f, fma_b = 0.9999999f;  // read at run time: nothing to fold at compile time

/// kRounds x kChains FMAs of `width` floats each; returns a sum so that none can be dropped.
__attribute__((target("avx2,fma"))) float fmaChainsAvx2() {
  __m256 acc[kChains];
  const __m256 a = _mm256_set1_ps(fma_a), b = _mm256_set1_ps(fma_b);
#pragma GCC unroll 12
  for (int c = 0; c < kChains; ++c) acc[c] = _mm256_set1_ps(static_cast<float>(c));
  for (long i = 0; i < kRounds; ++i) {
#pragma GCC unroll 12
    for (int c = 0; c < kChains; ++c) acc[c] = _mm256_fmadd_ps(a, b, acc[c]);
  }
  __m256 s = acc[0];
#pragma GCC unroll 12
  for (int c = 1; c < kChains; ++c) s = _mm256_add_ps(s, acc[c]);
  return _mm256_cvtss_f32(s);
}

__attribute__((target("avx512f"))) float fmaChainsAvx512() {
  __m512 acc[kChains];
  const __m512 a = _mm512_set1_ps(fma_a), b = _mm512_set1_ps(fma_b);
#pragma GCC unroll 12
  for (int c = 0; c < kChains; ++c) acc[c] = _mm512_set1_ps(static_cast<float>(c));
  for (long i = 0; i < kRounds; ++i) {
#pragma GCC unroll 12
    for (int c = 0; c < kChains; ++c) acc[c] = _mm512_fmadd_ps(a, b, acc[c]);
  }
  __m512 s = acc[0];
#pragma GCC unroll 12
  for (int c = 1; c < kChains; ++c) s = _mm512_add_ps(s, acc[c]);
  return _mm512_cvtss_f32(s);
}

/// Arg: vector width in floats (8: AVX2, 16: AVX-512).
void BM_FmaPeak(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const bool avx512 = width == 16;
  const bool supported = avx512 ? __builtin_cpu_supports("avx512f") != 0
                                : __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
  if (!supported) {
    state.SkipWithError(avx512 ? "this CPU has no AVX-512" : "this CPU has no AVX2 / FMA");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(avx512 ? fmaChainsAvx512() : fmaChainsAvx2());
  const double flops = 2.0 * width * kChains * kRounds;  // a multiply and an add per lane
  state.counters["FLOPs"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FmaPeak)->Arg(8)->Arg(16)->ArgName("floats")->Unit(benchmark::kMicrosecond);
#endif

bool pinTo(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

/// Restores the calling thread's CPUs when it leaves scope (threads made later inherit them).
class KeepAffinity {
 public:
  KeepAffinity() { ok_ = pthread_getaffinity_np(pthread_self(), sizeof set_, &set_) == 0; }
  ~KeepAffinity() {
    if (ok_) pthread_setaffinity_np(pthread_self(), sizeof set_, &set_);
  }
  KeepAffinity(const KeepAffinity&) = delete;
  KeepAffinity& operator=(const KeepAffinity&) = delete;

 private:
  cpu_set_t set_;
  bool ok_ = false;
};

/// One round trip per iteration: this thread (CPU 0) writes an odd number, the partner (CPU 1)
/// answers with the next even one.
void BM_CoreRoundTrip(benchmark::State& state) {
  const KeepAffinity keep;
  if (std::thread::hardware_concurrency() < 2 || !pinTo(0)) {
    state.SkipWithError("needs two CPUs this process may run on");
    return;
  }
  alignas(64) std::atomic<long> line{0};
  std::atomic<bool> stop{false}, pinned{false};
  std::thread partner([&] {
    pinned = pinTo(1);
    long seen = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      const long v = line.load(std::memory_order_acquire);
      if (v != seen && (v & 1)) line.store(v + 1, std::memory_order_release), seen = v + 1;
    }
  });
  long v = 0;
  for (auto _ : state) {
    line.store(++v, std::memory_order_release);
    while (line.load(std::memory_order_acquire) != v + 1) {
    }
    ++v;
  }
  stop = true;
  partner.join();
  if (!pinned) state.SkipWithError("could not pin the partner thread to CPU 1");
}
BENCHMARK(BM_CoreRoundTrip)->Unit(benchmark::kNanosecond)->MinTime(1.0)->UseRealTime();

}  // namespace
