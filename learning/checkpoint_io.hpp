#pragma once
// What a training checkpoint may be trusted with. The file is sealed like a model file (a magic
// line, the archive's length and an FNV-1a 64 checksum over it), so a damaged or truncated file is
// refused before LibTorch reads a byte of it; beneath the seal every tensor is checked for type,
// shape and length, and every count for its range, before anything is cast or indexed, so that even
// a well-sealed file from a buggy writer is refused with one line rather than read out of bounds.
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fb {

/// A checkpoint that cannot be used: one line, no LibTorch backtrace.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The sealed file's bytes around a LibTorch archive's bytes.
std::string sealCheckpoint(const std::string& archive);
/// The archive's bytes of a sealed file, verified; throws CheckpointError naming `source`.
std::string unsealCheckpoint(const std::string& file, const std::string& source);

/// Writes the archive sealed, atomically (fsync'd file and folder, then a rename).
void saveCheckpoint(torch::serialize::OutputArchive& ar, const std::filesystem::path& path);
/// Reads and verifies a sealed checkpoint into `ar`; throws CheckpointError.
void loadCheckpoint(const std::filesystem::path& path, torch::serialize::InputArchive& ar);

/// The archive's tensor `key`, checked to be 1-D, contiguous, of type `type` and, where `numel` is
/// not negative, of that many elements; throws CheckpointError naming the key.
torch::Tensor readChecked(torch::serialize::InputArchive& ar, const std::string& key, torch::Dtype type, int64_t numel = -1);
/// The same for an entry that older checkpoints lack: false when it is absent.
bool tryReadChecked(torch::serialize::InputArchive& ar, const std::string& key, torch::Dtype type, torch::Tensor& out,
                    int64_t numel = -1);
/// `x` as a whole number in [lo, hi]; throws CheckpointError naming `what`.
int64_t wholeIn(double x, int64_t lo, int64_t hi, const std::string& what);

/// The shape and type of each parameter and buffer of a module, in order.
struct ModuleLayout {
  std::vector<std::string> names;
  std::vector<std::vector<int64_t>> shapes;
  std::vector<c10::ScalarType> types;
};
ModuleLayout layoutOf(const torch::nn::Module& m);
/// Whether every tensor of `m` has the layout's shape and type, is contiguous and lies inside its
/// storage (LibTorch's load keeps a loaded tensor's type and shape, whatever the module had).
bool hasLayout(const torch::nn::Module& m, const ModuleLayout& layout);
/// Whether every Adam moment of `opt` has its parameter's shape and type, and lies in its storage.
bool adamStateFits(torch::optim::Adam& opt);

/// Runs `f`, turning any LibTorch or standard exception into one CheckpointError line.
template <class F>
void asCheckpointError(const std::string& source, F&& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    const std::string w = e.what();
    if (w.rfind(source, 0) == 0) throw;
    throw CheckpointError(source + ": " + w);
  } catch (const std::exception& e) {  // LibTorch's c10::Error among them: its first line, without the backtrace
    const std::string w = e.what();
    throw CheckpointError(source + ": damaged checkpoint: " + w.substr(0, w.find('\n')));
  }
}

}  // namespace fb
