#include "learning/update_kernels.hpp"

#include <algorithm>
#include <cmath>

#include "learning/dense_kernel.hpp"

#if defined(__x86_64__)
#define FB_KERNEL_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FB_KERNEL_CLONES
#endif

namespace fb::kernel {

FB_KERNEL_CLONES void layerNormRelu(int rows, int width, float* __restrict z, float* __restrict xhat,
                                    float* __restrict rstd, const float* __restrict gamma,
                                    const float* __restrict beta) {
  const float inv_w = 1.0f / static_cast<float>(width);
  for (int r = 0; r < rows; ++r, z += width, xhat += width) {
    const float mean = laneSum<16>(width, [z](int k) { return z[k]; }) * inv_w;
    const float sq = laneSum<16>(width, [z, mean](int k) { return (z[k] - mean) * (z[k] - mean); });
    const float inv = 1.0f / std::sqrt(sq * inv_w + 1e-5f);
    rstd[r] = inv;
    for (int k = 0; k < width; ++k) {
      xhat[k] = (z[k] - mean) * inv;
      z[k] = std::max(xhat[k] * gamma[k] + beta[k], 0.0f);
    }
  }
}

FB_KERNEL_CLONES void layerNormReluBackward(int rows, int width, const float* __restrict h,
                                            const float* __restrict xhat, const float* __restrict rstd,
                                            const float* __restrict gamma, const float* __restrict dh,
                                            float* __restrict dz, float* __restrict ggamma,
                                            float* __restrict gbeta) {
  std::fill(ggamma, ggamma + width, 0.0f);
  std::fill(gbeta, gbeta + width, 0.0f);
  const float inv_w = 1.0f / static_cast<float>(width);
  for (int r = 0; r < rows; ++r, h += width, xhat += width, dh += width, dz += width) {
    for (int k = 0; k < width; ++k) {
      const float dy = h[k] > 0.0f ? dh[k] : 0.0f;
      ggamma[k] += dy * xhat[k];
      gbeta[k] += dy;
      dz[k] = dy * gamma[k];  // dL/dxhat
    }
    const float m1 = laneSum<16>(width, [dz](int k) { return dz[k]; }) * inv_w;
    const float m2 = laneSum<16>(width, [dz, xhat](int k) { return dz[k] * xhat[k]; }) * inv_w;
    for (int k = 0; k < width; ++k) dz[k] = rstd[r] * (dz[k] - m1 - xhat[k] * m2);
  }
}

FB_KERNEL_CLONES void columnSums(int rows, int cols, const float* __restrict x, float* __restrict sum) {
  std::fill(sum, sum + cols, 0.0f);
  for (int r = 0; r < rows; ++r, x += cols)
    for (int o = 0; o < cols; ++o) sum[o] += x[o];
}

FB_KERNEL_CLONES void addTo(size_t n, const float* __restrict x, float* __restrict y) {
  for (size_t k = 0; k < n; ++k) y[k] += x[k];
}

FB_KERNEL_CLONES double squaredNorm(const float* x, size_t n) {
  double lanes[8] = {}, sum = 0.0;
  size_t k = 0;
  for (; k + 8 <= n; k += 8)
    for (int j = 0; j < 8; ++j) lanes[j] += static_cast<double>(x[k + j]) * x[k + j];
  for (; k < n; ++k) sum += static_cast<double>(x[k]) * x[k];
  for (double l : lanes) sum += l;
  return sum;
}

FB_KERNEL_CLONES void adamPolyak(const AdamStep& step, size_t n, const float* __restrict g, float* __restrict w,
                                 float* __restrict m, float* __restrict v, float* __restrict t) {
  const AdamStep a = step;  // a local copy: its fields cannot alias the arrays
  for (size_t j = 0; j < n; ++j) {
    const float gj = g[j] * a.scale;
    m[j] = m[j] * a.beta1 + gj * a.one_minus_beta1;
    v[j] = v[j] * a.beta2 + gj * gj * a.one_minus_beta2;
    w[j] = w[j] + a.step * (m[j] / (std::sqrt(v[j]) / a.root_bc2 + a.eps));
    t[j] = t[j] * a.keep + w[j] * a.take;
  }
}

}  // namespace fb::kernel
