#pragma once
// The one kernel of the LibTorch-free forward pass: a dense layer y = W x + b for a few samples
// at a time, in fp32. Weights are stored transposed in panels of 32 outputs ([in, 32] each, the
// outputs padded to a multiple of 8 by zero columns) so that each input element is broadcast
// against contiguous outputs and each panel is read front to back: no horizontal sums, any input
// width. The kernel is compiled for AVX-512, AVX2+FMA and the
// baseline ISA, and the loader picks the best the CPU has (GCC/Clang target_clones).
#include <vector>

namespace fb::kernel {

struct DenseWeights {
  int in = 0, out = 0;
  int out_pad = 0;        ///< out rounded up to a multiple of 8: the width of the outputs
  std::vector<float> wt;  ///< panels of 32 outputs (the last one narrower), each [in, width]; padding 0
  std::vector<float> b;   ///< [out_pad], padding entries 0
};

/// Packs a dense layer given as torch stores it (w row-major [out, in], b [out]) into `l`, reusing
/// its memory.
void packDense(const float* w, const float* b, int out, int in, DenseWeights& l);

/// For each of n samples s: y[s * y_stride + o] = b[o] + sum_i x[s * x_stride + i] * W[o, i] for
/// o < out_pad (padding outputs are 0), then max(., 0) when relu. y_stride >= out_pad.
void dense(const DenseWeights& l, const float* x, int x_stride, int n, float* y, int y_stride, bool relu);

}  // namespace fb::kernel
