#pragma once
// Process-wide settings that make LibTorch fast on small CPU machines: one intra-op thread and
// malloc thresholds raised so large temporaries are not handed back to the OS after every update.
namespace fb {
/// Call once at program start, before any tensor is created.
void configureTorchRuntime();
/// Threads of OpenBLAS's matrix products (1 unless a caller asks for more; LibTorch's intra-op
/// pool stays at 1: at the learner's sizes it does not split work, and beside a second OpenBLAS
/// thread it makes an update three times slower, BM_DqnUpdate).
void setBlasThreads(int threads);
/// Threads of the calling thread's OpenMP teams (libgomp's, which oneDNN and LibTorch use); found
/// at run time, so that no compiler needs OpenMP's header. Nothing when no OpenMP runtime is loaded.
void setOpenMpThreads(int threads);
}  // namespace fb
