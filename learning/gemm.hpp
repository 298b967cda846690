#pragma once
// The matrix products of the native update (learning/native_update.cpp), row-major, on the
// calling thread only, from one of two Debian libraries: OpenBLAS through CBLAS (the default, the
// library LibTorch's own products go to) or oneDNN's sgemm (libdnnl, which LibTorch depends on).
// OpenBLAS 0.3.21 runs its AVX2 (Haswell) kernel on the AMD EPYCs this was measured on, with or
// without AVX-512; oneDNN picks its kernel from the CPU's instruction sets, AVX-512 where there is
// one. The two sum in different orders, so they give runs of equal quality, not the same bytes.
#include <string>

namespace fb {

enum class Gemm { kOpenBlas, kOneDnn };

/// "openblas" or "onednn"; throws std::invalid_argument naming the choices otherwise.
Gemm parseGemm(const std::string& name);
std::string gemmName(Gemm g);

/// C = alpha op(A) op(B) + beta C, all row-major: op(A) is M x K, op(B) K x N, C M x N.
void sgemm(Gemm g, bool trans_a, bool trans_b, int m, int n, int k, float alpha, const float* a, int lda,
           const float* b, int ldb, float beta, float* c, int ldc);

}  // namespace fb
