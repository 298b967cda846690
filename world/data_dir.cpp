#include "world/data_dir.hpp"

#include <cstdlib>

namespace fb {

std::filesystem::path findDataDir(const char* argv0) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FB_DATA_DIR")) return env;
  if (fs::is_directory("data/maps")) return "data";
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec && argv0) exe = fs::absolute(argv0);
  for (fs::path d = exe.parent_path(); !d.empty() && d != d.root_path(); d = d.parent_path())
    if (fs::is_directory(d / "data" / "maps")) return d / "data";
  return "data";
}

}  // namespace fb
