#include "learning/dense_kernel.hpp"

#include <algorithm>
#include <cstring>

// The helpers below pass 32-byte vectors by value; they are always inlined into the clones, so the
// baseline ABI's warning about such values does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace fb::kernel {
namespace {

typedef float v8 __attribute__((vector_size(32)));

#if defined(__x86_64__)
#define FB_KERNEL_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FB_KERNEL_CLONES
#endif
#define FB_INLINE inline __attribute__((always_inline))

FB_INLINE v8 load(const float* p) {
  v8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

FB_INLINE void store(float* p, v8 v) { std::memcpy(p, &v, sizeof v); }

constexpr int kPanel = 32;  ///< outputs per panel of packed weights: four vectors

/// S samples x V vectors of 8 outputs whose weights w advance by `stride` floats per input: S * V
/// accumulators in registers, one pass over the inputs. The sum runs over inputs in order,
/// starting from the bias b.
template <int S, int V>
FB_INLINE void block(const float* w, int stride, const float* b, int in, const float* x, int x_stride, float* y,
                     int y_stride) {
  v8 acc[S][V];
  for (int v = 0; v < V; ++v) {
    const v8 bias = load(b + 8 * v);
    for (int s = 0; s < S; ++s) acc[s][v] = bias;
  }
  for (int i = 0; i < in; ++i, w += stride) {
    __builtin_prefetch(w + 8 * stride);
    v8 wv[V];
    for (int v = 0; v < V; ++v) wv[v] = load(w + 8 * v);
    for (int s = 0; s < S; ++s) {
      const float xs = x[s * x_stride + i];
      for (int v = 0; v < V; ++v) acc[s][v] += wv[v] * xs;
    }
  }
  for (int s = 0; s < S; ++s)
    for (int v = 0; v < V; ++v) store(y + s * y_stride + 8 * v, acc[s][v]);
}

/// All outputs of S samples, panel by panel: a full panel at once, a narrower last panel 8
/// outputs at a time.
template <int S>
FB_INLINE void samples(const DenseWeights& l, const float* x, int x_stride, float* y, int y_stride) {
  for (int o0 = 0; o0 < l.out_pad; o0 += kPanel) {
    const float* w = l.wt.data() + static_cast<size_t>(o0) * l.in;
    const int width = std::min(kPanel, l.out_pad - o0);
    if (width == kPanel) {
      block<S, kPanel / 8>(w, kPanel, l.b.data() + o0, l.in, x, x_stride, y + o0, y_stride);
      continue;
    }
    for (int j = 0; j < width; j += 8)
      block<S, 1>(w + j, width, l.b.data() + o0 + j, l.in, x, x_stride, y + o0 + j, y_stride);
  }
}

FB_KERNEL_CLONES void denseClones(const DenseWeights& l, const float* x, int x_stride, int n, float* y, int y_stride) {
  int s = 0;
  for (; s + 3 <= n; s += 3) samples<3>(l, x + s * x_stride, x_stride, y + s * y_stride, y_stride);
  if (n - s == 2) samples<2>(l, x + s * x_stride, x_stride, y + s * y_stride, y_stride);
  if (n - s == 1) samples<1>(l, x + s * x_stride, x_stride, y + s * y_stride, y_stride);
}

}  // namespace

void packDense(const float* w, const float* b, int out, int in, DenseWeights& l) {
  l.in = in, l.out = out, l.out_pad = (out + 7) / 8 * 8;
  l.wt.resize(static_cast<size_t>(in) * l.out_pad);
  l.b.assign(b, b + out);
  l.b.resize(l.out_pad, 0.0f);
  // Panel by panel, eight rows of W at a time become eight contiguous floats of each input's row.
  for (int o0 = 0; o0 < l.out_pad; o0 += 8) {
    const int panel = o0 / kPanel * kPanel, width = std::min(kPanel, l.out_pad - panel);
    float* dst = l.wt.data() + static_cast<size_t>(panel) * in + (o0 - panel);
    const float* src = w + static_cast<size_t>(o0) * in;
    const int rows = std::min(8, out - o0);
    for (int i = 0; i < in; ++i, dst += width) {
      if (rows == 8) {
        for (int k = 0; k < 8; ++k) dst[k] = src[k * in + i];
      } else {
        for (int k = 0; k < 8; ++k) dst[k] = k < rows ? src[k * in + i] : 0.0f;
      }
    }
  }
}

void dense(const DenseWeights& l, const float* x, int x_stride, int n, float* y, int y_stride, bool relu) {
  denseClones(l, x, x_stride, n, y, y_stride);
  if (!relu) return;
  for (int s = 0; s < n; ++s)
    for (float* p = y + s * y_stride; p < y + s * y_stride + l.out_pad; ++p) *p = std::max(*p, 0.0f);
}

}  // namespace fb::kernel
