#include "learning/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

#include "world/map.hpp"

namespace fb {
namespace {

std::vector<float> exampleInput(int64_t n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> x(n);
  for (auto& v : x) v = u(rng);
  return x;
}

std::vector<float> runExample(QNetwork& net, const std::vector<float>& x) {
  torch::NoGradGuard g;
  net->eval();
  const torch::Tensor in = torch::from_blob(const_cast<float*>(x.data()), {1, static_cast<int64_t>(x.size())}).clone();
  const torch::Tensor out = net->forward(in).contiguous();
  return std::vector<float>(out.data_ptr<float>(), out.data_ptr<float>() + out.numel());
}

}  // namespace

std::string fnv1a64(const std::string& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

void saveModel(const std::filesystem::path& path, QNetwork& net, const ModelInfo& info) {
  std::ostringstream weights;
  torch::save(net, weights);
  const std::string w = weights.str();
  const std::vector<float> x = exampleInput(info.arch.inputs);
  const std::vector<float> y = runExample(net, x);

  YAML::Emitter h;
  h.SetFloatPrecision(9);
  h.SetDoublePrecision(17);
  h << YAML::BeginMap;
  h << YAML::Key << "format" << YAML::Value << kModelFormat;
  h << YAML::Key << "observation_size" << YAML::Value << info.observation_size;
  h << YAML::Key << "stack" << YAML::Value << info.stack;
  h << YAML::Key << "inputs" << YAML::Value << info.arch.inputs;
  h << YAML::Key << "action_table" << YAML::Value << info.actions.name;
  h << YAML::Key << "actions" << YAML::Value << YAML::BeginSeq;
  for (const Command& c : info.actions.actions) h << YAML::Flow << YAML::BeginSeq << c.v << c.w << YAML::EndSeq;
  h << YAML::EndSeq;
  h << YAML::Key << "architecture" << YAML::Value << YAML::Flow << YAML::BeginMap
    << YAML::Key << "dueling" << YAML::Value << info.arch.dueling << YAML::Key << "hidden"
    << YAML::Value << info.arch.hidden << YAML::Key << "layers" << YAML::Value << info.arch.layers
    << YAML::Key << "head" << YAML::Value << info.arch.head << YAML::Key << "actions"
    << YAML::Value << info.arch.actions << YAML::EndMap;
  h << YAML::Key << "parameters" << YAML::Value << parameterCount(net);
  h << YAML::Key << "ablations" << YAML::Value << YAML::Flow << info.ablations;
  h << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : info.settings) h << YAML::Key << k << YAML::Value << v;
  h << YAML::EndMap;
  h << YAML::Key << "weights_bytes" << YAML::Value << w.size();
  h << YAML::Key << "weights_fnv1a64" << YAML::Value << fnv1a64(w);
  h << YAML::Key << "example_input" << YAML::Value << YAML::Flow << x;
  h << YAML::Key << "expected_output" << YAML::Value << YAML::Flow << y;
  h << YAML::EndMap;
  const std::string header = h.c_str();
  std::ostringstream file;
  file << kModelFormat << "\n" << header.size() << "\n" << header << w;
  writeFileAtomically(path, file.str());
}

LoadedModel loadModel(const std::filesystem::path& path) {
  const std::string src = path.string();
  auto bad = [&](const std::string& what) -> ModelError { return ModelError(src + ": " + what); };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();

  const std::string magic = std::string(kModelFormat) + "\n";
  if (bytes.compare(0, magic.size(), magic) != 0) throw bad(std::string("not a formation-bench model (expected '") + kModelFormat + "' on the first line)");
  size_t pos = magic.size();
  const size_t nl = bytes.find('\n', pos);
  if (nl == std::string::npos) throw bad("truncated model file (no header)");
  size_t header_len = 0;
  try {
    header_len = std::stoul(bytes.substr(pos, nl - pos));
  } catch (...) {
    throw bad("corrupt model header length");
  }
  pos = nl + 1;
  if (pos + header_len > bytes.size()) throw bad("truncated model file (header cut short)");
  YAML::Node h;
  try {
    h = YAML::Load(bytes.substr(pos, header_len));
  } catch (const YAML::Exception& e) {
    throw bad("corrupt model header: " + e.msg);
  }
  const std::string weights = bytes.substr(pos + header_len);

  LoadedModel m;
  ModelInfo& info = m.info;
  try {
    if (h["format"].as<std::string>() != kModelFormat) throw bad("wrong model format tag");
    info.observation_size = h["observation_size"].as<int>();
    info.stack = h["stack"].as<int>();
    info.arch.inputs = h["inputs"].as<int64_t>();
    const YAML::Node a = h["architecture"];
    info.arch.dueling = a["dueling"].as<bool>();
    info.arch.hidden = a["hidden"].as<int64_t>();
    info.arch.layers = a["layers"].as<int64_t>();
    info.arch.head = a["head"].as<int64_t>();
    info.arch.actions = a["actions"].as<int64_t>();
    info.actions.name = h["action_table"].as<std::string>();
    for (const auto& c : h["actions"]) info.actions.actions.push_back({c[0].as<double>(), c[1].as<double>()});
    for (const auto& s : h["ablations"]) info.ablations.push_back(s.as<std::string>());
    for (const auto& kv : h["settings"]) info.settings[kv.first.as<std::string>()] = kv.second.as<std::string>();
    if (h["weights_bytes"].as<size_t>() != weights.size())
      throw bad("truncated or padded model file (weights are " + std::to_string(weights.size()) +
                " bytes, header says " + h["weights_bytes"].as<std::string>() + ")");
    if (h["weights_fnv1a64"].as<std::string>() != fnv1a64(weights)) throw bad("model weights fail their checksum (corrupt file)");
  } catch (const YAML::Exception& e) {
    throw bad("incomplete model header: " + e.msg);
  }
  if (info.observation_size != 36)
    throw bad("model expects " + std::to_string(info.observation_size) + " observation features; this world gives 36");
  if (info.stack < 1 || info.arch.inputs != info.observation_size * info.stack)
    throw bad("model input size does not match its observation size and stack depth");
  if (info.actions.size() != info.arch.actions || info.actions.size() < 1)
    throw bad("model action table does not match its output size");
  for (const Command& c : info.actions.actions)
    if (!std::isfinite(c.v) || !std::isfinite(c.w)) throw bad("model action table has a non-finite entry");

  m.net = QNetwork(info.arch);
  try {
    std::istringstream ws(weights);
    torch::load(m.net, ws);
  } catch (const c10::Error& e) {
    throw bad("weights do not fit the recorded architecture");
  }
  std::vector<float> x, y;
  try {
    x = h["example_input"].as<std::vector<float>>();
    y = h["expected_output"].as<std::vector<float>>();
  } catch (const YAML::Exception& e) {
    throw bad("model header lacks its example input and output");
  }
  if (static_cast<int64_t>(x.size()) != info.arch.inputs || static_cast<int64_t>(y.size()) != info.arch.actions)
    throw bad("model example has the wrong size");
  const std::vector<float> got = runExample(m.net, x);
  for (size_t i = 0; i < y.size(); ++i)
    if (!(std::abs(got[i] - y[i]) <= 1e-4f * (1.0f + std::abs(y[i]))))
      throw bad("model fails its self-check (output " + std::to_string(i) + " is " + std::to_string(got[i]) +
                ", expected " + std::to_string(y[i]) + ")");
  info.hash = "fnv1a64:" + fnv1a64(bytes);
  return m;
}

}  // namespace fb
