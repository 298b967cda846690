#pragma once
// Where the shipped data lives (maps, models, presets, condition sets), for every layer above.
#include <filesystem>

namespace fb {

/// The folder holding maps/ and models/: $FB_DATA_DIR, ./data, or next to the executable (found
/// from /proc/self/exe, else from argv0 when given).
std::filesystem::path findDataDir(const char* argv0 = nullptr);

}  // namespace fb
