#include "learning/gemm.hpp"

#include <cblas.h>
#include <dnnl.h>

#include <stdexcept>

#include "learning/runtime.hpp"

namespace fb {

Gemm parseGemm(const std::string& name) {
  if (name == "openblas") return Gemm::kOpenBlas;
  if (name == "onednn") return Gemm::kOneDnn;
  throw std::invalid_argument("--gemm must be openblas or onednn");
}

std::string gemmName(Gemm g) { return g == Gemm::kOneDnn ? "onednn" : "openblas"; }

namespace {

/// oneDNN threads its products with OpenMP (libgomp, which libdnnl and LibTorch load): a team of
/// one on every thread that calls it, since the update's helper thread is not an OpenMP thread and
/// starts with a team of all cores.
void oneOpenMpThread() {
  thread_local bool set = false;
  if (!set) setOpenMpThreads(1), set = true;
}

}  // namespace

void sgemm(Gemm g, bool trans_a, bool trans_b, int m, int n, int k, float alpha, const float* a, int lda,
           const float* b, int ldb, float beta, float* c, int ldc) {
  if (g == Gemm::kOpenBlas) {
    cblas_sgemm(CblasRowMajor, trans_a ? CblasTrans : CblasNoTrans, trans_b ? CblasTrans : CblasNoTrans, m, n, k,
                alpha, a, lda, b, ldb, beta, c, ldc);
    return;
  }
  oneOpenMpThread();
  if (dnnl_sgemm(trans_a ? 'T' : 'N', trans_b ? 'T' : 'N', m, n, k, alpha, a, lda, b, ldb, beta, c, ldc) != dnnl_success)
    throw std::runtime_error("oneDNN sgemm failed");
}

}  // namespace fb
