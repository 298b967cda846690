#pragma once
// The element-wise loops of the native update (learning/native_update.hpp): LayerNorm forward and
// backward, column sums, the gradient's squared norm, and Adam fused with the Polyak step. Each is
// compiled for AVX-512, AVX2+FMA and the baseline ISA, and the loader picks the best the CPU has
// (as the dense kernel of learning/dense_kernel.hpp); in the baseline build alone, these loops were
// a quarter of an update.
#include <cstddef>

namespace fb::kernel {

/// In place over rows x width values z: xhat = (z - mean) / sqrt(var + 1e-5) (biased variance per
/// row), rstd = 1 / sqrt(var + 1e-5) per row, z <- max(xhat gamma + beta, 0).
void layerNormRelu(int rows, int width, float* z, float* xhat, float* rstd, const float* gamma, const float* beta);

/// The gradient through ReLU and LayerNorm: dy = dh where h > 0; ggamma = sum over rows of dy xhat,
/// gbeta = sum of dy; dz = rstd (dxhat - mean(dxhat) - xhat mean(dxhat xhat)) with dxhat = dy gamma.
void layerNormReluBackward(int rows, int width, const float* h, const float* xhat, const float* rstd,
                           const float* gamma, const float* dh, float* dz, float* ggamma, float* gbeta);

/// sum[o] = sum over rows of x[r, o].
void columnSums(int rows, int cols, const float* x, float* sum);

/// y[k] += x[k] for k < n.
void addTo(size_t n, const float* x, float* y);

/// Sum of squares of n floats, accumulated in double.
double squaredNorm(const float* x, size_t n);

struct AdamStep {
  float beta1, one_minus_beta1, beta2, one_minus_beta2;
  float step;       ///< -lr / (1 - beta1^t)
  float root_bc2;   ///< sqrt(1 - beta2^t)
  float eps;
  float keep, take; ///< Polyak: target <- keep target + take weight
  float scale;      ///< the clip's factor on the gradient (1: no clip)
};

/// torch's Adam (no weight decay, no AMSGrad) on n weights w with moments m, v and gradient g
/// (scaled by a.scale first), then the target t <- keep t + take w.
void adamPolyak(const AdamStep& a, size_t n, const float* g, float* w, float* m, float* v, float* t);

}  // namespace fb::kernel
