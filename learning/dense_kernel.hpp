#pragma once
// The one kernel of the LibTorch-free forward pass: a dense layer y = W x + b for a few samples
// at a time, in fp32. Weights are stored transposed in panels of 32 outputs ([in, 32] each, the
// outputs padded to a multiple of 8 by zero columns) so that each input element is broadcast
// against contiguous outputs and each panel is read front to back: no horizontal sums, any input
// width. The kernel is compiled for AVX-512, AVX2+FMA and the
// baseline ISA, and the loader picks the best the CPU has (GCC/Clang target_clones).
#include <cstddef>
#include <new>
#include <vector>

namespace fb::kernel {

/// Allocates on 64-byte boundaries, so that no vector load of the packed weights straddles two
/// cache lines (a plain vector's memory is 16-byte aligned: every other 32-byte load would).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
  friend bool operator!=(const CacheLineAllocator&, const CacheLineAllocator&) { return false; }
};

struct DenseWeights {
  int in = 0, out = 0;
  int out_pad = 0;        ///< out rounded up to a multiple of 8: the width of the outputs
  std::vector<float, CacheLineAllocator<float>> wt;  ///< panels of 32 outputs (the last one narrower), each [in, width]; padding 0
  std::vector<float> b;   ///< [out_pad], padding entries 0
};

/// Packs a dense layer given as torch stores it (w row-major [out, in], b [out]) into `l`, reusing
/// its memory.
void packDense(const float* w, const float* b, int out, int in, DenseWeights& l);

/// For each of n samples s: y[s * y_stride + o] = b[o] + sum_i x[s * x_stride + i] * W[o, i] for
/// o < out_pad (padding outputs are 0), then max(., 0) when relu. y_stride >= out_pad.
void dense(const DenseWeights& l, const float* x, int x_stride, int n, float* y, int y_stride, bool relu);

/// Sum of f(k) for k < n in `Lanes` interleaved partial sums (lane j takes k = j mod Lanes, in
/// order), then the terms past the last full group, then the lanes in order: a form the compiler
/// turns into vector adds, where one running sum is a chain of dependent scalar adds.
template <int Lanes, class F>
inline float laneSum(int n, F f) {
  float lanes[Lanes] = {};
  int k = 0;
  for (; k + Lanes <= n; k += Lanes)
    for (int j = 0; j < Lanes; ++j) lanes[j] += f(k + j);
  float sum = 0.0f;
  for (; k < n; ++k) sum += f(k);
  for (float l : lanes) sum += l;
  return sum;
}

}  // namespace fb::kernel
