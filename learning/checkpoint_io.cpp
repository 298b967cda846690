#include "learning/checkpoint_io.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "learning/model_file.hpp"
#include "world/formation_env.hpp"
#include "world/map.hpp"

namespace fb {
namespace {
constexpr const char* kMagic = "formation-bench-checkpoint/1";

bool fitsStorage(const torch::Tensor& t) {
  if (!t.defined() || !t.is_contiguous() || !t.has_storage()) return false;
  const size_t need = static_cast<size_t>(t.storage_offset() + t.numel()) * t.element_size();
  return t.storage().nbytes() >= need;
}
}  // namespace

std::string sealCheckpoint(const std::string& archive) {
  return std::string(kMagic) + "\n" + std::to_string(archive.size()) + "\nfnv1a64:" + fnv1a64(archive) + "\n" + archive;
}

std::string unsealCheckpoint(const std::string& file, const std::string& source) {
  auto bad = [&](const std::string& why) { return CheckpointError(source + ": " + why); };
  const std::string magic = std::string(kMagic) + "\n";
  if (file.compare(0, magic.size(), magic) != 0)
    throw bad(std::string("not a sealed checkpoint (expected '") + kMagic + "' on the first line)");
  size_t pos = magic.size();
  const size_t nl1 = file.find('\n', pos);
  const std::string len = nl1 == std::string::npos ? "" : file.substr(pos, nl1 - pos);
  if (len.empty() || len.size() > 15 || len.find_first_not_of("0123456789") != std::string::npos)
    throw bad("truncated or corrupt checkpoint (length line)");
  pos = nl1 + 1;
  const size_t nl2 = file.find('\n', pos);
  const std::string sum = nl2 == std::string::npos ? "" : file.substr(pos, nl2 - pos);
  if (sum.size() != 24 || sum.rfind("fnv1a64:", 0) != 0) throw bad("truncated or corrupt checkpoint (checksum line)");
  const std::string body = file.substr(nl2 + 1);
  if (body.size() != std::stoull(len))
    throw bad("truncated or padded checkpoint (" + std::to_string(body.size()) + " bytes, its seal says " + len + ")");
  if (sum.substr(8) != fnv1a64(body)) throw bad("checkpoint fails its checksum (corrupt file)");
  return body;
}

void saveCheckpoint(torch::serialize::OutputArchive& ar, const std::filesystem::path& path) {
  std::ostringstream os;
  ar.save_to(os);
  writeFileAtomically(path, sealCheckpoint(os.str()));
}

void loadCheckpoint(const std::filesystem::path& path, torch::serialize::InputArchive& ar) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path.string() + ": cannot open the checkpoint");
  std::stringstream ss;
  ss << in.rdbuf();
  std::istringstream body(unsealCheckpoint(ss.str(), path.string()));
  asCheckpointError(path.string(), [&] { ar.load_from(body); });
}

torch::Tensor readChecked(torch::serialize::InputArchive& ar, const std::string& key, torch::Dtype type, int64_t numel) {
  torch::Tensor t;
  if (!tryReadChecked(ar, key, type, t, numel)) throw CheckpointError("checkpoint lacks '" + key + "'");
  return t;
}

bool tryReadChecked(torch::serialize::InputArchive& ar, const std::string& key, torch::Dtype type, torch::Tensor& out,
                    int64_t numel) {
  if (!ar.try_read(key, out)) return false;
  if (out.scalar_type() != type || out.dim() != 1 || !fitsStorage(out) || (numel >= 0 && out.numel() != numel))
    throw CheckpointError("checkpoint entry '" + key + "' has the wrong type or length");
  return true;
}

int64_t wholeIn(double x, int64_t lo, int64_t hi, const std::string& what) {
  if (!isWholeIn(x, static_cast<double>(lo), static_cast<double>(hi)))
    throw CheckpointError("checkpoint: " + what + " is not a whole number in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  return static_cast<int64_t>(x);
}

ModuleLayout layoutOf(const torch::nn::Module& m) {
  ModuleLayout l;
  for (const auto& list : {m.named_parameters(), m.named_buffers()})
    for (const auto& p : list) {
      l.names.push_back(p.key());
      l.shapes.push_back(p.value().sizes().vec());
      l.types.push_back(p.value().scalar_type());
    }
  return l;
}

bool hasLayout(const torch::nn::Module& m, const ModuleLayout& layout) {
  size_t i = 0;
  for (const auto& list : {m.named_parameters(), m.named_buffers()})
    for (const auto& p : list) {
      if (i >= layout.names.size() || p.key() != layout.names[i] || p.value().sizes().vec() != layout.shapes[i] ||
          p.value().scalar_type() != layout.types[i] || !fitsStorage(p.value()))
        return false;
      ++i;
    }
  return i == layout.names.size();
}

bool adamStateFits(torch::optim::Adam& opt) {
  for (const auto& group : opt.param_groups())
    for (const auto& p : group.params()) {
      const auto it = opt.state().find(c10::guts::to_string(p.unsafeGetTensorImpl()));
      if (it == opt.state().end()) continue;
      const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
      for (const torch::Tensor* t : {&s.exp_avg(), &s.exp_avg_sq()})
        if (t->sizes() != p.sizes() || t->scalar_type() != p.scalar_type() || !fitsStorage(*t)) return false;
      if (s.max_exp_avg_sq().defined() && s.max_exp_avg_sq().numel() > 0 &&
          (s.max_exp_avg_sq().sizes() != p.sizes() || !fitsStorage(s.max_exp_avg_sq())))
        return false;
      if (s.step() < 0) return false;
    }
  return true;
}

}  // namespace fb
