#include "learning/runtime.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

#include <cstdlib>

namespace fb {

namespace {

/// Calls the loaded library's `name(threads)`, if one is loaded.
void callThreadSetter(const char* name, int threads) {
  using SetThreads = void (*)(int);
  if (auto fn = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, name))) fn(threads);
}

}  // namespace

void setBlasThreads(int threads) {
  // OpenBLAS reads its environment when it is loaded, before main: tell it directly. With more
  // than one thread its pool spins in sched_yield, so callers that multiply matrices from
  // several threads at once keep it at 1.
  for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads"}) callThreadSetter(name, threads);
}

void setOpenMpThreads(int threads) { callThreadSetter("omp_set_num_threads", threads); }

void configureTorchRuntime() {
  setenv("OMP_NUM_THREADS", "1", 0);
  setenv("OPENBLAS_NUM_THREADS", "1", 0);
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  setBlasThreads(1);
  torch::set_num_threads(1);
  torch::set_num_interop_threads(1);
}

}  // namespace fb
