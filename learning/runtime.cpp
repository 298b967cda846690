#include "learning/runtime.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

#include <cstdlib>

namespace fb {

void configureTorchRuntime() {
  setenv("OMP_NUM_THREADS", "1", 0);
  setenv("OPENBLAS_NUM_THREADS", "1", 0);
  // OpenBLAS reads its environment when it is loaded, before main: tell it directly. Its own
  // thread pool would otherwise spin in sched_yield and serialise the actor's and the learner's
  // matrix products behind one lock.
  using SetThreads = void (*)(int);
  for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads"})
    if (auto fn = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, name))) fn(1);
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  torch::set_num_threads(1);
  torch::set_num_interop_threads(1);
}

}  // namespace fb
