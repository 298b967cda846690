#pragma once
// Process-wide settings that make LibTorch fast on small CPU machines: one intra-op thread and
// malloc thresholds raised so large temporaries are not handed back to the OS after every update.
namespace fb {
/// Call once at program start, before any tensor is created.
void configureTorchRuntime();
}  // namespace fb
