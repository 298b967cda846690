#include "learning/runtime.hpp"

#include <malloc.h>
#include <torch/torch.h>

#include <cstdlib>

namespace fb {

void configureTorchRuntime() {
  setenv("OMP_NUM_THREADS", "1", 0);
  setenv("OPENBLAS_NUM_THREADS", "1", 0);
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  torch::set_num_threads(1);
  torch::set_num_interop_threads(1);
}

}  // namespace fb
