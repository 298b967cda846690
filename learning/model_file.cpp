#include "learning/model_file.hpp"

#include "learning/checkpoint_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

#include "world/map.hpp"

namespace fb {
namespace {

constexpr const char* kChecksumPrefix = "fnv1a64:";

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

namespace {

/// The YAML header of a model file whose serialised weights are `w`.
std::string modelHeader(QNetwork& net, const ModelInfo& info, const std::string& w) {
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
  if (info.guidance.mode != Guidance::kGate) {  // absent means the paper's gate guidance
    h << YAML::Key << "guidance" << YAML::Value << guidanceName(info.guidance.mode);
    h << YAML::Key << "guidance_lookahead_m" << YAML::Value << info.guidance.lookahead_m;
    h << YAML::Key << "guidance_margin_m" << YAML::Value << info.guidance.margin_m;
  }
  if (info.sensing != Sensing::kPaper) h << YAML::Key << "sensing" << YAML::Value << sensingName(info.sensing);
  h << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : info.settings) h << YAML::Key << k << YAML::Value << v;
  h << YAML::EndMap;
  h << YAML::Key << "weights_bytes" << YAML::Value << w.size();
  h << YAML::Key << "weights_fnv1a64" << YAML::Value << fnv1a64(w);
  h << YAML::Key << "example_input" << YAML::Value << YAML::Flow << x;
  h << YAML::Key << "expected_output" << YAML::Value << YAML::Flow << y;
  h << YAML::EndMap;
  return h.c_str();
}

}  // namespace

std::string modelFileBytes(QNetwork& net, const ModelInfo& info) {
  std::ostringstream weights;
  torch::save(net, weights);
  const std::string w = weights.str();
  const std::string header = modelHeader(net, info, w);
  const std::string body = header + w;
  std::ostringstream file;
  file << kModelFormat << "\n" << header.size() << "\n" << kChecksumPrefix << fnv1a64(body) << "\n" << body;
  return file.str();
}

void saveModel(const std::filesystem::path& path, QNetwork& net, const ModelInfo& info) {
  writeFileAtomically(path, modelFileBytes(net, info));
}

namespace {

using Fail = std::function<ModelError(const std::string&)>;

/// The parts of a model file: the header text and the weights, checksum verified.
struct ModelParts {
  std::string header, weights, file_hash;
};

/// The next '\n'-terminated line from `pos` (at most `max` characters), or throws.
std::string takeLine(const std::string& bytes, size_t& pos, size_t max, const Fail& bad, const char* what) {
  const size_t nl = bytes.find('\n', pos);
  if (nl == std::string::npos || nl - pos > max) throw bad(std::string("truncated or corrupt model file (") + what + ")");
  std::string line = bytes.substr(pos, nl - pos);
  pos = nl + 1;
  return line;
}

ModelParts splitModelFile(const std::string& bytes, const Fail& bad) {
  const std::string magic = std::string(kModelFormat) + "\n";
  if (bytes.compare(0, magic.size(), magic) != 0) {
    if (bytes.rfind("formation-bench-model/1\n", 0) == 0)
      throw bad("model file of the older format formation-bench-model/1 (its checksum covers the weights only); "
                "convert it with scripts/upgrade_model.py");
    throw bad(std::string("not a formation-bench model (expected '") + kModelFormat + "' on the first line)");
  }
  size_t pos = magic.size();
  const std::string len_text = takeLine(bytes, pos, 12, bad, "header length");
  if (len_text.empty() || len_text.find_first_not_of("0123456789") != std::string::npos)
    throw bad("corrupt model header length '" + len_text.substr(0, 12) + "'");
  const unsigned long long header_len = std::stoull(len_text);
  const std::string sum = takeLine(bytes, pos, 64, bad, "checksum line");
  if (sum.rfind(kChecksumPrefix, 0) != 0 || sum.size() != std::strlen(kChecksumPrefix) + 16)
    throw bad("corrupt model checksum line");
  if (header_len > bytes.size() - pos) throw bad("truncated model file (header cut short)");
  const std::string body = bytes.substr(pos);
  if (sum.substr(std::strlen(kChecksumPrefix)) != fnv1a64(body))
    throw bad("model file fails its checksum (header or weights corrupt or truncated)");
  return {body.substr(0, header_len), body.substr(header_len), "fnv1a64:" + fnv1a64(bytes)};
}

/// An integer field of the header within [lo, hi].
int64_t intField(const YAML::Node& n, const std::string& name, int64_t lo, int64_t hi, const Fail& bad) {
  if (!n || !n.IsScalar()) throw bad("model header lacks '" + name + "'");
  int64_t v = 0;
  try {
    v = n.as<int64_t>();
  } catch (const YAML::Exception&) {
    throw bad("model header field '" + name + "' is not an integer");
  }
  if (v < lo || v > hi)
    throw bad("model header field '" + name + "' is " + std::to_string(v) + ", outside [" + std::to_string(lo) + ", " +
              std::to_string(hi) + "]");
  return v;
}

/// The header's sensing (absent: the paper's).
Sensing readSensing(const YAML::Node& h, const Fail& bad) {
  if (!h["sensing"]) return Sensing::kPaper;
  const std::string name = h["sensing"].as<std::string>();
  try {
    return parseSensing(name);
  } catch (const std::invalid_argument&) {
    throw bad("model names an unknown sensing '" + name + "' (known: paper, follower)");
  }
}

void readArchitecture(const YAML::Node& h, ModelInfo& info, const Fail& bad) {
  info.sensing = readSensing(h, bad);
  info.observation_size = static_cast<int>(intField(h["observation_size"], "observation_size", 1, 4096, bad));
  const int world = observationSize(info.sensing);
  if (info.observation_size != world)
    throw bad("model expects " + std::to_string(info.observation_size) + " observation features; this world gives " +
              std::to_string(world) + " with " + sensingName(info.sensing) + " sensing");
  info.stack = static_cast<int>(intField(h["stack"], "stack", 1, 16, bad));
  info.arch.inputs = intField(h["inputs"], "inputs", 1, 4096 * 16, bad);
  if (info.arch.inputs != int64_t{info.observation_size} * info.stack)
    throw bad("model input size does not match its observation size and stack depth");
  const YAML::Node a = h["architecture"];
  if (!a || !a.IsMap()) throw bad("model header lacks 'architecture'");
  info.arch.dueling = a["dueling"].as<bool>();
  info.arch.hidden = intField(a["hidden"], "architecture.hidden", 1, 4096, bad);
  info.arch.layers = intField(a["layers"], "architecture.layers", 1, 16, bad);
  info.arch.head = intField(a["head"], "architecture.head", 1, 4096, bad);
  info.arch.actions = intField(a["actions"], "architecture.actions", 1, 1024, bad);
}

void readActions(const YAML::Node& h, ModelInfo& info, const Fail& bad) {
  info.actions.name = h["action_table"].as<std::string>();
  ActionTable named;
  try {
    named = actionTable(info.actions.name);
  } catch (const std::invalid_argument& e) {
    throw bad(std::string("model names an ") + e.what());  // actionTable's "unknown action table ..." and the known ones
  }
  const YAML::Node list = h["actions"];
  if (!list || !list.IsSequence()) throw bad("model header lacks 'actions'");
  for (const auto& c : list) {
    if (!c.IsSequence() || c.size() != 2) throw bad("model action table entries must be [v, w] pairs");
    info.actions.actions.push_back({c[0].as<double>(), c[1].as<double>()});
  }
  if (info.actions.size() != info.arch.actions) throw bad("model action table does not match its output size");
  for (int i = 0; i < named.size(); ++i) {
    const Command& got = info.actions.actions[i];
    if (!(std::abs(got.v - named.actions[i].v) <= 1e-12 && std::abs(got.w - named.actions[i].w) <= 1e-12))
      throw bad("model action " + std::to_string(i) + " differs from the '" + info.actions.name + "' table");
  }
}

void readGuidance(const YAML::Node& h, ModelInfo& info, const Fail& bad) {
  if (!h["guidance"]) return;
  const std::string name = h["guidance"].as<std::string>();
  try {
    info.guidance.mode = parseGuidance(name);
  } catch (const std::invalid_argument&) {
    throw bad("model names an unknown guidance '" + name + "' (known: gate, path)");
  }
  if (!h["guidance_lookahead_m"]) throw bad("model header lacks 'guidance_lookahead_m'");
  const double l = h["guidance_lookahead_m"].as<double>();
  if (!validGuidanceLookahead(l)) throw bad("model header field 'guidance_lookahead_m' must be in (0, 10]");
  info.guidance.lookahead_m = l;
  if (!h["guidance_margin_m"]) throw bad("model header lacks 'guidance_margin_m'");
  const double m = h["guidance_margin_m"].as<double>();
  if (!validGuidanceMargin(m)) throw bad("model header field 'guidance_margin_m' must be in [0, 1]");
  info.guidance.margin_m = m;
}

ModelInfo readHeader(const YAML::Node& h, const std::string& weights, const Fail& bad) {
  if (!h.IsMap()) throw bad("model header is not a YAML map");
  if (h["format"].as<std::string>() != kModelFormat) throw bad("wrong model format tag");
  ModelInfo info;
  readArchitecture(h, info, bad);
  readActions(h, info, bad);
  for (const auto& s : h["ablations"]) info.ablations.push_back(s.as<std::string>());
  readGuidance(h, info, bad);
  for (const auto& kv : h["settings"]) info.settings[kv.first.as<std::string>()] = kv.second.as<std::string>();
  if (h["weights_bytes"].as<size_t>() != weights.size())
    throw bad("truncated or padded model file (weights are " + std::to_string(weights.size()) + " bytes, header says " +
              h["weights_bytes"].as<std::string>() + ")");
  if (h["weights_fnv1a64"].as<std::string>() != fnv1a64(weights)) throw bad("model weights fail their checksum (corrupt file)");
  return info;
}

QNetwork buildNetwork(const YAML::Node& h, const ModelInfo& info, const std::string& weights, const Fail& bad) {
  QNetwork net(info.arch);
  if (parameterCount(net) != intField(h["parameters"], "parameters", 1, int64_t{1} << 40, bad))
    throw bad("model parameter count does not match its architecture");
  const ModuleLayout layout = layoutOf(*net);
  try {
    std::istringstream ws(weights);
    torch::load(net, ws);
  } catch (const c10::Error&) {
    throw bad("weights do not fit the recorded architecture");
  }
  // LibTorch's load keeps each loaded tensor's own type and shape: a sealed file from a buggy
  // writer could hand a float layer a byte tensor, which the forward pass would read past its end.
  if (!hasLayout(*net, layout)) throw bad("weights of another shape or type than the recorded architecture");
  return net;
}

void selfCheck(const YAML::Node& h, const ModelInfo& info, QNetwork& net, const Fail& bad) {
  std::vector<float> x, y;
  try {
    x = h["example_input"].as<std::vector<float>>();
    y = h["expected_output"].as<std::vector<float>>();
  } catch (const YAML::Exception&) {
    throw bad("model header lacks its example input and output");
  }
  if (static_cast<int64_t>(x.size()) != info.arch.inputs || static_cast<int64_t>(y.size()) != info.arch.actions)
    throw bad("model example has the wrong size");
  const std::vector<float> got = runExample(net, x);
  for (size_t i = 0; i < y.size(); ++i)
    if (!(std::abs(got[i] - y[i]) <= 1e-4f * (1.0f + std::abs(y[i]))))
      throw bad("model fails its self-check (output " + std::to_string(i) + " is " + std::to_string(got[i]) +
                ", expected " + std::to_string(y[i]) + ")");
}

LoadedModel parseModel(const std::string& bytes, const Fail& bad) {
  const ModelParts parts = splitModelFile(bytes, bad);
  YAML::Node h;
  LoadedModel m;
  try {
    h = YAML::Load(parts.header);
    m.info = readHeader(h, parts.weights, bad);
  } catch (const YAML::Exception& e) {
    throw bad("corrupt or incomplete model header: " + e.msg);
  }
  m.net = buildNetwork(h, m.info, parts.weights, bad);
  selfCheck(h, m.info, m.net, bad);
  m.info.hash = parts.file_hash;
  return m;
}

}  // namespace

LoadedModel loadModelFromBytes(const std::string& bytes, const std::string& source) {
  const Fail bad = [&](const std::string& what) {
    std::string line = source + ": " + what;  // one line, whatever the file's bytes put in `what`
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    return ModelError(line);
  };
  try {
    return parseModel(bytes, bad);
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw bad("cannot load model: " + what);
  }
}

LoadedModel loadModel(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path.string() + ": cannot open model file");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadModelFromBytes(ss.str(), path.string());
}

}  // namespace fb
