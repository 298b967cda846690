// libFuzzer target: resuming from a checkpoint. A real checkpoint of a tiny run is made once; each
// input is a list of edits to its tensors (a value, the length, the type, the shape, or the entry
// dropped), after which the checkpoint is sealed again and read as --resume reads it. Every edit
// must either be taken or refused with one CheckpointError line; a crash, a sanitizer report or
// any other exception is a finding. The seal itself is left to the unit tests: random bytes
// behind a correct seal would mostly test LibTorch's archive parser, which is not ours, so the
// networks' and optimizer's archives (byte tensors) are only retyped, reshaped or dropped.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "learning/checkpoint_io.hpp"
#include "learning/runtime.hpp"
#include "learning/trainer.hpp"

namespace {
namespace fs = std::filesystem;

fb::TrainSettings tinyRun() {
  fb::TrainSettings s;
  s.maps = "easy";
  s.episodes = 40;
  s.envs = 2;
  s.hidden = 8;
  s.head = 8;
  s.buffer = 256;
  s.batch = 16;
  s.learning_starts = 32;
  s.n_step = 2;
  s.average_tau = 0.05;
  s.validate_every = 0;
  s.stop_after = 6;
  return s;
}

fs::path g_run, g_edit;
std::map<std::string, torch::Tensor> g_entries;

bool isArchive(const std::string& key) {
  return key == "online" || key == "target" || key == "optimizer" || key == "average";
}

torch::Tensor edited(torch::Tensor t, bool archive, uint8_t op, uint32_t pos, double value) {
  const int64_t n = t.numel();
  switch (op % 4) {
    case 0:  // one value
      if (archive || n == 0) return t;
      try {
        torch::Tensor c = t.clone();
        c.view({-1})[pos % n].fill_(value);
        return c;
      } catch (const std::exception&) {  // a value the type cannot hold: no edit
        return t;
      }
    case 1: {  // the length
      if (archive) return t;
      const int64_t len = pos % (n + 3);
      if (len <= n) return t.narrow(0, 0, len).clone();
      return torch::cat({t, torch::zeros({len - n}, t.options())});
    }
    case 2: {  // the type
      const torch::Dtype types[] = {torch::kFloat32, torch::kFloat64, torch::kInt64, torch::kUInt8, torch::kInt32};
      return t.to(types[pos % 5]);
    }
    default:  // the shape
      return n % 2 == 0 && n > 0 ? t.reshape({2, n / 2}) : t.unsqueeze(0);
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fb::configureTorchRuntime();
  g_run = fs::temp_directory_path() / ("fuzz_checkpoint_" + std::to_string(::getpid()));
  g_edit = g_run.string() + "_edit";
  fs::remove_all(g_run);
  fb::Trainer(tinyRun(), g_run, false).run();
  std::ifstream in(g_run / "checkpoint.pt", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::istringstream body(fb::unsealCheckpoint(ss.str(), "base"));
  torch::serialize::InputArchive ar;
  ar.load_from(body);
  for (const std::string& k : ar.keys()) ar.read(k, g_entries[k]);
  fs::remove_all(g_edit);
  fs::copy(g_run, g_edit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::map<std::string, torch::Tensor> entries = g_entries;
  constexpr size_t kEdit = 14;  // key, op, position (4 bytes), value (8 bytes)
  for (size_t at = 0; at + kEdit <= size && at < 8 * kEdit; at += kEdit) {
    auto it = entries.begin();
    std::advance(it, data[at] % entries.size());
    uint32_t pos;
    double value;
    std::memcpy(&pos, data + at + 2, 4);
    std::memcpy(&value, data + at + 6, 8);
    if (data[at + 1] >= 250) {
      entries.erase(it);
      if (entries.empty()) break;
      continue;
    }
    it->second = edited(it->second, isArchive(it->first), data[at + 1], pos, value);
  }
  torch::serialize::OutputArchive out;
  for (const auto& [k, t] : entries) out.write(k, t);
  fb::saveCheckpoint(out, g_edit / "checkpoint.pt");
  try {
    fb::Trainer(tinyRun(), g_edit, true).checkCheckpoint();
  } catch (const fb::CheckpointError& e) {
    if (std::strchr(e.what(), '\n') != nullptr) {
      std::cerr << "CheckpointError of more than one line: " << e.what() << "\n";
      std::abort();
    }
  }
  return 0;
}
