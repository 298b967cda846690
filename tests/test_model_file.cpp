// Tests of model files: the round trip, and every way a bad file is refused on one line.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "world/action_table.hpp"
#include "learning/dqn_controller.hpp"
#include "learning/model_file.hpp"
#include "learning/q_network.hpp"
#include "tests/learning_test_helpers.hpp"

namespace fb {
namespace {

void expectModelRefused(const std::filesystem::path& p, const std::string& fragment) {
  try {
    loadModel(p);
    FAIL() << "accepted a bad model";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

TEST(ModelFile, RoundTripGivesTheSameNetwork) {
  const auto dir = tempDir("model_rt");
  const auto path = savedModel(dir);
  LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.stack, 3);
  EXPECT_EQ(m.info.actions.size(), 40);
  EXPECT_TRUE(m.info.arch.dueling);
  EXPECT_EQ(m.info.settings.at("episodes"), "1");
  EXPECT_EQ(m.info.hash.rfind("fnv1a64:", 0), 0u);
  torch::manual_seed(3);
  QNetwork ref(QNetworkOptions{});
  torch::Tensor x = torch::randn({4, 108});
  torch::NoGradGuard g;
  EXPECT_TRUE(torch::allclose(ref->forward(x), m.net->forward(x)));
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, RefusesTruncatedRandomAndMismatchedFiles) {
  const auto dir = tempDir("model_bad");
  const auto good = savedModel(dir);
  const std::string bytes = slurp(good);
  const auto p = dir / "bad.pt";
  // Truncated anywhere: in the magic line, the length, the checksum line, the header, the weights.
  for (size_t cut : {size_t{10}, size_t{26}, size_t{40}, size_t{300}, size_t{3000}, bytes.size() / 2, bytes.size() - 1}) {
    spit(p, bytes.substr(0, cut));
    expectModelRefused(p, cut < 24 ? "not a formation-bench model" : "");
  }
  std::mt19937 rng(5);
  std::string noise(5000, '\0');
  for (auto& c : noise) c = static_cast<char>(rng());
  spit(p, noise);
  expectModelRefused(p, "not a formation-bench model");
  std::string corrupt = bytes;
  corrupt[corrupt.size() - 5000] ^= 0x5a;
  spit(p, corrupt);
  expectModelRefused(p, "checksum");
  expectModelRefused(dir / "missing.pt", "cannot open");
  std::filesystem::remove_all(dir);
}

/// The model file with one header edit applied and its checksum line recomputed, so that only
/// the field validation can catch it.
std::string resealed(const std::string& bytes, const std::string& from, const std::string& to) {
  const size_t l1 = bytes.find('\n'), l2 = bytes.find('\n', l1 + 1), l3 = bytes.find('\n', l2 + 1);
  std::string header_len = bytes.substr(l1 + 1, l2 - l1 - 1);
  std::string body = bytes.substr(l3 + 1);
  const size_t at = body.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return bytes;
  body.replace(at, from.size(), to);
  const size_t n = std::stoul(header_len) + to.size() - from.size();
  return bytes.substr(0, l1 + 1) + std::to_string(n) + "\nfnv1a64:" + fnv1a64(body) + "\n" + body;
}

TEST(ModelFile, ChecksumCoversTheHeader) {
  const auto dir = tempDir("model_hdr");
  const std::string bytes = slurp(savedModel(dir));
  const auto p = dir / "bad.pt";
  std::string edited = bytes;
  edited.replace(edited.find("episodes: 1"), 11, "episodes: 2");  // a setting, not validated otherwise
  spit(p, edited);
  expectModelRefused(p, "checksum");
  std::string length = bytes;
  length[length.find('\n') + 1] = '-';  // the header length's first digit
  spit(p, length);
  expectModelRefused(p, "header length");
  std::filesystem::remove_all(dir);
}

/// Each {from, to, fragment}: the model file `bytes` with that one header edit, resealed, is
/// refused with a one-line error containing `fragment` (written to `p`).
void expectEditsRefused(const std::string& bytes, const std::filesystem::path& p,
                        const std::vector<std::array<std::string, 3>>& edits) {
  for (const auto& [from, to, fragment] : edits) {
    if (from == to) continue;
    SCOPED_TRACE(from + " -> " + to);
    spit(p, resealed(bytes, from, to));
    expectModelRefused(p, fragment);
  }
}

TEST(ModelFile, EveryHeaderFieldIsValidatedBeforeAnythingIsBuilt) {
  const auto dir = tempDir("model_fields");
  const std::string bytes = slurp(savedModel(dir));
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"observation_size: 36", "observation_size: 40", "observation features"},
      {"observation_size: 36", "observation_size: x", "not an integer"},
      {"stack: 3", "stack: -3", "'stack' is -3"},
      {"stack: 3", "stack: 2", "input size"},
      {"inputs: 108", "inputs: 99999999999", "'inputs'"},
      {"hidden: 256", "hidden: -256", "architecture.hidden"},
      {"hidden: 256", "hidden: 255", "parameter count"},
      {"head: 128", "head: 0", "architecture.head"},
      {"layers: 3", "layers: -1", "architecture.layers"},
      {"layers: 3", "layers: 4", "parameter count"},
      {"dueling: true", "dueling: maybe", "header"},
      {"actions: 40}", "actions: 41}", "action table does not match"},
      {"action_table: golden", "action_table: random", "unknown action table"},
      {"action_table: golden", "action_table: even", "differs from the 'even' table"},
      {"[0.5, 1]", "[0.5, 0.9]", "action 39 differs"},
      {"[0.5, 1]", "[0.5]", "[v, w] pairs"},
      {"format: formation-bench-model/2", "format: formation-bench-model/9", "format tag"},
      {"weights_bytes: ", "weights_bytes: 1", "padded"},
      {"weights_fnv1a64: ", "weights_fnv1a64: 0", "weights fail"},
      {"example_input: [", "example_input: [0.5, ", "example has the wrong size"},
      {"expected_output: [", "expected_output: [", ""},
      {"parameters: ", "parameters: 1", "parameter count"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, CappedActionTableRoundTrips) {
  const auto dir = tempDir("model_capped");
  ModelInfo info = paperModelInfo();
  info.actions = actionTable("golden@0.4");
  const auto path = savedModel(dir, info, "capped.pt");
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.actions.name, "golden@0.4");
  EXPECT_EQ(m.info.actions.actions[39].v, 0.4);
  EXPECT_EQ(DqnController(m).info().actions.actions[39].v, 0.4);  // the controller drives the capped table
  const std::string bytes = slurp(path);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"action_table: golden@0.4", "action_table: golden@0.3", "differs from the 'golden@0.3' table"},
      {"action_table: golden@0.4", "action_table: golden@fast", "unknown action table 'golden@fast'"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, GuidanceIsRecordedAndValidated) {
  const auto dir = tempDir("model_guidance");
  ModelInfo info = paperModelInfo();
  info.guidance = {Guidance::kPath, 2.0, 0.25};
  const auto path = savedModel(dir, info, "path.pt");
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.guidance.mode, Guidance::kPath);
  EXPECT_EQ(m.info.guidance.lookahead_m, 2.0);
  EXPECT_EQ(m.info.guidance.margin_m, 0.25);
  // A controller of the model asks the world for the model's guidance.
  EXPECT_TRUE(DqnController(m).guidance() == (GuidanceSettings{Guidance::kPath, 2.0, 0.25}));
  const std::string bytes = slurp(path);
  // Without the field a model is the paper's gate guidance.
  EXPECT_EQ(loadModel(savedModel(dir)).info.guidance.mode, Guidance::kGate);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"guidance: path", "guidance: teleport", "unknown guidance 'teleport'"},
      {"guidance_lookahead_m: 2", "guidance_lookahead_m: -2", "guidance_lookahead_m"},
      {"guidance_lookahead_m: 2", "guidance_lookahead_m: .nan", "guidance_lookahead_m"},
      {"guidance_lookahead_m: 2", "guidance_lookahead: 2", "lacks 'guidance_lookahead_m'"},
      {"guidance_margin_m: 0.25", "guidance_margin_m: 7", "guidance_margin_m"},
      {"guidance_margin_m: 0.25", "guidance_margin: 0.25", "lacks 'guidance_margin_m'"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, SensingIsRecordedAndFixesTheObservationSize) {
  const auto dir = tempDir("model_sensing");
  QNetworkOptions o;
  o.inputs = 57 * 3, o.hidden = 16, o.head = 8;
  const ModelInfo info{o, 57, 3, goldenRatioActions(), {}, {{"episodes", "1"}}, "", {}, Sensing::kFollower};
  const auto path = savedModel(dir, info, "follower.pt", 4);
  const LoadedModel m = loadModel(path);
  EXPECT_EQ(m.info.sensing, Sensing::kFollower);
  EXPECT_EQ(m.info.observation_size, 57);
  EXPECT_EQ(DqnController(m).sensing(), Sensing::kFollower);
  // Without the field a model senses as the paper's.
  EXPECT_EQ(loadModel(savedModel(dir)).info.sensing, Sensing::kPaper);
  const std::string bytes = slurp(path);
  const auto p = dir / "bad.pt";
  const std::vector<std::array<std::string, 3>> edits{
      {"sensing: follower", "sensing: sonar", "unknown sensing 'sonar'"},
      // A 57-feature model without its sensing field does not fit the paper's 36 features.
      {"sensing: follower", "sensinq: follower", "this world gives 36 with paper sensing"},
  };
  expectEditsRefused(bytes, p, edits);
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, OlderFormatIsRefusedWithTheWayToConvertIt) {
  const auto dir = tempDir("model_v1");
  std::string bytes = slurp(savedModel(dir));
  bytes.replace(0, std::strlen(kModelFormat), "formation-bench-model/1");
  const auto p = dir / "old.pt";
  spit(p, bytes);
  expectModelRefused(p, "upgrade_model.py");
  std::filesystem::remove_all(dir);
}

// Inputs the fuzzer found (fuzz/regressions/model, in the fuzz target's encoding: an odd first
// byte means "put a correct checksum line in front"): each is refused with a one-line ModelError.
TEST(ModelFile, FuzzRegressionsAreRefusedOnOneLine) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("fuzz/regressions/model")) {
    const std::string raw = slurp(e.path());
    ASSERT_FALSE(raw.empty());
    std::string bytes = raw.substr(1);
    if (raw[0] & 1) {
      const size_t nl = bytes.find('\n');
      const std::string body = nl == std::string::npos ? "" : bytes.substr(nl + 1);
      bytes = std::string(kModelFormat) + "\n" + bytes.substr(0, nl) + "\nfnv1a64:" + fnv1a64(body) + "\n" + body;
    }
    try {
      loadModelFromBytes(bytes, e.path().string());
      ADD_FAILURE() << e.path() << " was accepted";
    } catch (const ModelError& err) {
      EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos) << e.path();
    }
    ++n;
  }
  EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace fb
