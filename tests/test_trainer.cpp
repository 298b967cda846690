// Tests of the trainer: schedules, ablations, settings, checkpoints and resume, validation, and a
// run that learns.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "world/action_table.hpp"
#include "learning/checkpoint_io.hpp"
#include "learning/curriculum.hpp"
#include "learning/frame_stack.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "learning/q_network.hpp"
#include "learning/trainer.hpp"
#include "learning/worker.hpp"
#include "world/formation_env.hpp"
#include "world/seeding.hpp"
#include "tests/learning_test_helpers.hpp"

namespace fb {
namespace {

TEST(Trainer, TimeoutsAreStoredAsNonTerminal) {
  StepResult timeout;
  timeout.outcome = Outcome::kTimeout;
  timeout.truncated = true;
  EXPECT_FALSE(storedAsTerminal(timeout));
  StepResult crash;
  crash.outcome = Outcome::kLeaderCollision;
  crash.terminated = true;
  EXPECT_TRUE(storedAsTerminal(crash));
  // And the world reports a time limit as a truncation, not a termination.
  Map m;
  m.bounds_max = {10, 10};
  m.obstacles = {{{9.5, 9.5}, {0.2, 0.2}, 0.0}};
  m.goal = {{8.0, 8.0}, 0.3};
  EnvSettings es;
  es.max_decisions = 3;
  FormationEnv env(es);
  env.reset(m, {2, 2, 0}, {1.1, 2, 0});
  StepResult r;
  for (int k = 0; k < 3; ++k) r = env.step({0.0, 0.0});
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_FALSE(storedAsTerminal(r));
}

TEST(Schedules, EpsilonBetaAndCurriculum) {
  TrainSettings s;
  EXPECT_DOUBLE_EQ(epsilonForEpisode(s, 0), 1.0);
  EXPECT_NEAR(epsilonForEpisode(s, 1000), std::pow(0.9997, 1000), 1e-12);
  EXPECT_DOUBLE_EQ(epsilonForEpisode(s, 30000), 0.02);
  EXPECT_DOUBLE_EQ(perBeta(s, 0.0), 0.4);
  EXPECT_NEAR(perBeta(s, 0.5), 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(perBeta(s, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(learningRate(s, 0.7), 5e-4);  // the paper's: constant
  TrainSettings anneal;
  anneal.lr_end = 1e-4;
  EXPECT_DOUBLE_EQ(learningRate(anneal, 0.0), 5e-4);
  EXPECT_NEAR(learningRate(anneal, 0.5), 3e-4, 1e-15);
  EXPECT_DOUBLE_EQ(learningRate(anneal, 3.0), 1e-4);
  anneal.lr_end = 1e-3;
  EXPECT_THROW(validate(anneal), std::invalid_argument);  // an "annealing" upward
  CurriculumSettings c;
  std::mt19937_64 rng(1);
  const EpisodeConfig p1 = curriculumEpisode(c, 9999, 40000, rng);
  EXPECT_EQ(p1.phase, 1);
  EXPECT_DOUBLE_EQ(p1.d_collision_m, 0.35);
  EXPECT_NEAR((p1.map.gates[0].to - p1.map.gates[0].from).norm(), 3.0, 1e-12);
  const EpisodeConfig mid = curriculumEpisode(c, 20000, 40000, rng);
  EXPECT_EQ(mid.phase, 2);
  EXPECT_NEAR(mid.progress, 0.5, 1e-12);
  EXPECT_NEAR(mid.d_collision_m, 0.425, 1e-12);
  EXPECT_NEAR((mid.map.gates[0].to - mid.map.gates[0].from).norm(), 2.5, 1e-9);
  EXPECT_NEAR((mid.map.gates[1].to - mid.map.gates[1].from).norm(), 1.5, 1e-9);
  const EpisodeConfig p3 = curriculumEpisode(c, 30000, 40000, rng);
  EXPECT_EQ(p3.phase, 3);
  EXPECT_DOUBLE_EQ(p3.d_collision_m, 0.5);
  EXPECT_NEAR((p3.map.gates[0].to - p3.map.gates[0].from).norm(), 2.0, 1e-9);
  // The paper's curriculum keeps the door in the right wall; varied layouts move it in phase 3.
  int moved_spec = 0, moved_varied = 0;
  CurriculumSettings v = c;
  v.family = CurriculumSettings::Family::kVaried;
  for (int i = 0; i < 200; ++i) {
    moved_spec += curriculumEpisode(c, 30000 + i, 40000, rng).map.goal.position.x() < 8.0;
    moved_varied += curriculumEpisode(v, 30000 + i, 40000, rng).map.goal.position.x() < 8.0;
  }
  EXPECT_EQ(moved_spec, 0);
  EXPECT_GT(moved_varied, 120);  // 3 of 4 doors are elsewhere under a random symmetry
  EXPECT_NEAR(curriculumEpisode(v, 0, 40000, rng).map.goal.position.x(), 8.7, 1e-12);  // phase 1 as the paper
  // The suite family: phase 3 in suite rooms of the training half, none of them a test room.
  CurriculumSettings su = c;
  su.family = curriculumFamily("suite");
  for (int i = 0; i < 5; ++i) {
    const EpisodeConfig e = curriculumEpisode(su, 30000 + i, 40000, rng);
    ASSERT_EQ(e.map.name.rfind("suite-", 0), 0u) << e.map.name;
    EXPECT_GE(std::stoull(e.map.name.substr(6)), uint64_t{1} << 63) << e.map.name;
  }
  EXPECT_EQ(curriculumEpisode(su, 20000, 40000, rng).phase, 2);
  EXPECT_THROW(curriculumFamily("sideways"), std::invalid_argument);
  EXPECT_EQ(curriculumFamily("spec"), CurriculumSettings::Family::kPaper);
}

TEST(Ablations, ParseAndDesign) {
  EXPECT_THROW(parseAblations("no-magic"), std::invalid_argument);
  TrainSettings s;
  s.ablation = "no-stacking,no-golden-ratio,no-dueling,no-per,no-follower-safety";
  const AgentDesign d = designFor(s);
  EXPECT_EQ(d.stack, 1);
  EXPECT_EQ(d.net.inputs, 36);
  EXPECT_FALSE(d.net.dueling);
  EXPECT_FALSE(d.prioritized);
  EXPECT_EQ(d.actions.name, "even");
  EXPECT_FALSE(d.follower_safety);
  const AgentDesign full = designFor(TrainSettings{});
  EXPECT_EQ(full.net.inputs, 108);
  EXPECT_TRUE(full.net.dueling && full.prioritized && full.follower_safety);
}

TEST(Ablations, TrainingWorldTakesTheRewardSwitches) {
  TrainSettings s;
  const EnvSettings paper = envSettingsFor(s, designFor(s));
  EXPECT_DOUBLE_EQ(paper.reward.follower_buffer_m, 0.40);
  EXPECT_DOUBLE_EQ(paper.reward.follower_safety_penalty, 0.5);
  EXPECT_DOUBLE_EQ(paper.reward.formation_cap_m, 1.0);
  EXPECT_DOUBLE_EQ(paper.reward.formation_weight, 0.3);
  EXPECT_DOUBLE_EQ(paper.reward.leader_safety_penalty, 0.0);
  s.follower_buffer = 0.55, s.follower_penalty = 1.5, s.formation_cap = 3.0, s.max_decisions = 250;
  s.leader_buffer = 0.3, s.leader_penalty = 0.8, s.formation_weight = 0.75;
  s.ablation = "no-follower-safety";
  const EnvSettings es = envSettingsFor(s, designFor(s));
  EXPECT_DOUBLE_EQ(es.reward.follower_buffer_m, 0.55);
  EXPECT_DOUBLE_EQ(es.reward.follower_safety_penalty, 1.5);
  EXPECT_DOUBLE_EQ(es.reward.formation_cap_m, 3.0);
  EXPECT_EQ(es.max_decisions, 250);
  EXPECT_DOUBLE_EQ(es.reward.leader_buffer_m, 0.3);
  EXPECT_DOUBLE_EQ(es.reward.leader_safety_penalty, 0.8);
  EXPECT_DOUBLE_EQ(es.reward.formation_weight, 0.75);
  EXPECT_FALSE(es.reward.follower_safety);
}

TrainSettings tinySettings(const std::filesystem::path& map) {
  TrainSettings s;
  s.maps = map.string();
  s.episodes = 24;
  s.envs = 4;
  s.buffer = 2000;
  s.batch = 32;
  s.learning_starts = 64;
  s.hidden = 32;
  s.head = 16;
  s.validate_every = 0;
  s.validation_episodes = 2;
  s.max_decisions = 60;
  return s;
}

TEST(Trainer, CheckpointRoundTripAndResume) {
  const auto dir = tempDir("resume");
  const auto map = openMapFile(dir);
  TrainSettings s = tinySettings(map);
  const auto out = dir / "run";
  {
    Trainer t(s, out, false);
    const TrainSummary r = t.run();
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.episodes_done, 24);
  }
  for (const char* f : {"checkpoint.pt", "model_last.pt", "model_best.pt", "training.csv", "settings.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  // Refuses to overwrite a run without --resume.
  EXPECT_THROW(Trainer(s, out, false).run(), std::invalid_argument);
  // Resume with a larger budget: continues from episode 24.
  s.episodes = 40;
  Trainer t2(s, out, true);
  const TrainSummary r2 = t2.run();
  EXPECT_EQ(r2.episodes_done, 40);
  std::ifstream csv(out / "training.csv");
  std::string line;
  int rows = 0, last = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    ++rows;
    last = std::stoi(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, 40);
  EXPECT_EQ(last, 40);
  EXPECT_NO_THROW(loadModel(out / "model_last.pt"));
  std::filesystem::remove_all(dir);
}

namespace {
std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void writeBytes(const std::filesystem::path& p, const std::string& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << b;
}
}  // namespace

/// A checkpoint flipped, truncated or padded anywhere is refused with one line, before a log is
/// touched; the sealed original still resumes.
TEST(Trainer, ADamagedCheckpointIsRefusedWithOneLine) {
  const auto dir = tempDir("damaged");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.stop_after = 10;
  const auto out = dir / "run";
  Trainer(s, out, false).run();
  const std::string good = fileBytes(out / "checkpoint.pt"), log = fileBytes(out / "training.csv");
  s.stop_after = 0;
  std::mt19937_64 r(5);
  for (int k = 0; k < 12; ++k) {
    std::string bad = good;
    if (k == 0) bad.resize(bad.size() / 2);
    else if (k == 1) bad += "x";
    else for (int f = 0; f < 5; ++f) bad[good.size() / 4 + r() % (3 * good.size() / 4)] ^= static_cast<char>(1 + r() % 255);
    writeBytes(out / "checkpoint.pt", bad);
    try {
      Trainer(s, out, true).run();
      ADD_FAILURE() << "damage " << k << " was taken";
    } catch (const CheckpointError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    EXPECT_EQ(fileBytes(out / "training.csv"), log) << "damage " << k << " touched the log";
  }
  writeBytes(out / "checkpoint.pt", good);
  EXPECT_NO_THROW(Trainer(s, out, true).checkCheckpoint());
  // a well-sealed file that holds the wrong thing is refused by the checks beneath the seal
  writeBytes(out / "checkpoint.pt", sealCheckpoint("not an archive"));
  EXPECT_THROW(Trainer(s, out, true).checkCheckpoint(), CheckpointError);
  std::filesystem::remove_all(dir);
}

TEST(CheckpointIo, SealAndWholeNumbers) {
  const std::string sealed = sealCheckpoint("abc");
  EXPECT_EQ(unsealCheckpoint(sealed, "x"), "abc");
  EXPECT_THROW(unsealCheckpoint(sealed.substr(0, sealed.size() - 1), "x"), CheckpointError);
  std::string flipped = sealed;
  flipped.back() ^= 1;
  EXPECT_THROW(unsealCheckpoint(flipped, "x"), CheckpointError);
  EXPECT_EQ(wholeIn(3.0, 0, 5, "n"), 3);
  for (double bad : {-1.0, 6.0, 2.5, std::nan("")}) EXPECT_THROW(wholeIn(bad, 0, 5, "n"), CheckpointError);
}

/// LibTorch's load keeps a loaded tensor's type: the layout check sees a byte tensor under a
/// float parameter, and a moment of another shape in Adam's state.
TEST(CheckpointIo, LayoutChecksSeeAnotherTypeOrShape) {
  QNetwork net(QNetworkOptions{8, 16, 2, 8, 4, true});
  const ModuleLayout layout = layoutOf(*net);
  EXPECT_TRUE(hasLayout(*net, layout));
  {
    torch::NoGradGuard g;
    net->named_parameters()[0].value().set_(torch::zeros(net->named_parameters()[0].value().sizes(), torch::kUInt8));
  }
  EXPECT_FALSE(hasLayout(*net, layout));
  QNetwork other(QNetworkOptions{8, 16, 2, 8, 4, true});
  torch::optim::Adam adam(other->parameters(), torch::optim::AdamOptions(1e-3));
  EXPECT_TRUE(adamStateFits(adam));
  auto loss = other->forward(torch::ones({1, 8})).sum();
  loss.backward();
  adam.step();
  EXPECT_TRUE(adamStateFits(adam));
  auto& st = static_cast<torch::optim::AdamParamState&>(
      *adam.state().at(c10::guts::to_string(other->parameters()[0].unsafeGetTensorImpl())));
  st.exp_avg(torch::zeros({3}));
  EXPECT_FALSE(adamStateFits(adam));
}

TEST(Worker, ASecondPostBeforeAWaitIsRefusedAndTheDestructorFinishesAPostedJob) {
  std::atomic<int> ran{0};
  {
    Worker w;
    w.post([&] { ++ran; });
    EXPECT_THROW(w.post([&] { ran += 10; }), std::logic_error);
    w.wait();
    EXPECT_EQ(ran, 1);
    w.post([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++ran;
    });
  }  // destroyed with a posted job that was not waited for: it still runs to its end
  EXPECT_EQ(ran, 2);
}

TEST(Trainer, CountsAndSeedsAreCappedInsideTheirStreams) {
  for (auto edit : std::vector<std::function<void(TrainSettings&)>>{
           [](TrainSettings& s) { s.episodes = kMaxEpisodes + 1; },
           [](TrainSettings& s) { s.validation_episodes = kMaxValidationEpisodes + 1; },
           [](TrainSettings& s) { s.seed = static_cast<int64_t>(kMaxStreamSeed) + 1; },
           [](TrainSettings& s) { s.hold_at_stop = true; }}) {
    TrainSettings s;
    edit(s);
    EXPECT_THROW(validate(s), std::invalid_argument);
  }
  TrainSettings ok;
  ok.episodes = kMaxEpisodes;
  ok.seed = static_cast<int64_t>(kMaxStreamSeed);
  EXPECT_NO_THROW(validate(ok));
}

/// Column `k` (from 0) of each data row of a CSV file.
std::vector<std::string> csvColumn(const std::filesystem::path& file, int k) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; i <= k; ++i) std::getline(ss, cell, ',');
    out.push_back(cell);
  }
  return out;
}

TEST(Trainer, ReplayHoldsEveryStepByEachValidation) {
  // The learner adds each vector step's transitions at the start of its next job; a validation
  // (and a checkpoint) adds those still pending first. With one environment and one-step returns,
  // a validation right after episode E must see one transition per decision of episodes 1..E.
  const auto dir = tempDir("replay_count");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.envs = 1;
  s.validate_every = 4;
  Trainer(s, dir / "run", false).run();
  const auto lengths = csvColumn(dir / "run" / "training.csv", 6);
  const auto episodes = csvColumn(dir / "run" / "diagnostics.csv", 0);
  const auto replay = csvColumn(dir / "run" / "diagnostics.csv", 11);
  ASSERT_EQ(lengths.size(), 24u);
  ASSERT_EQ(replay.size(), 6u);
  int64_t steps = 0;
  size_t row = 0;
  for (size_t e = 0; e < lengths.size(); ++e) {
    steps += std::stoll(lengths[e]);
    if (row < episodes.size() && std::stoll(episodes[row]) == static_cast<int64_t>(e + 1)) {
      EXPECT_EQ(std::stoll(replay[row++]), steps) << "validation at episode " << e + 1;
    }
  }
  EXPECT_EQ(row, replay.size());
  EXPECT_GT(steps, s.learning_starts) << "the run must learn, so that its learner adds the transitions";
  std::filesystem::remove_all(dir);
}

TEST(Trainer, KeepValidatedSavesEachValidatedNetworkAndLeavesTheModelsAlone) {
  // --keep-validated writes one model per validation; the one of the last best episode is
  // model_best.pt byte for byte, and the run's model files are those of a run without the flag.
  const auto dir = tempDir("keep_validated");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.validate_every = 4;
  Trainer(s, dir / "plain", false).run();
  s.keep_validated = true;
  Trainer(s, dir / "kept", false).run();
  const auto episodes = csvColumn(dir / "kept" / "validation.csv", 0);
  const auto best = csvColumn(dir / "kept" / "validation.csv", 4);
  ASSERT_EQ(episodes.size(), 6u);
  std::string best_episode;
  for (size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_TRUE(std::filesystem::exists(dir / "kept" / "validated" / ("episode-" + episodes[i] + ".pt"))) << episodes[i];
    if (best[i] == "1") best_episode = episodes[i];
  }
  ASSERT_FALSE(best_episode.empty());
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "kept" / "validated")) files += e.is_regular_file();
  EXPECT_EQ(files, episodes.size());
  const std::string model_best = slurp(dir / "kept" / "model_best.pt");
  EXPECT_EQ(slurp(dir / "kept" / "validated" / ("episode-" + best_episode + ".pt")), model_best);
  EXPECT_EQ(model_best, slurp(dir / "plain" / "model_best.pt"));
  EXPECT_EQ(slurp(dir / "kept" / "model_last.pt"), slurp(dir / "plain" / "model_last.pt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plain" / "validated"));
  EXPECT_NO_THROW(loadModel(dir / "kept" / "validated" / ("episode-" + episodes[0] + ".pt")));
  std::filesystem::remove_all(dir);
}

TEST(Trainer, CurriculumThroughRunFollowsItsPhases) {
  const auto dir = tempDir("curriculum_run");
  TrainSettings s = tinySettings(openMapFile(dir));
  s.curriculum = true;
  s.episodes = 40;
  s.max_decisions = 30;
  Trainer(s, dir / "run", false).run();
  std::ifstream csv(dir / "run" / "training.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  std::set<int64_t> starts;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string episode, start, phase, eps, outcome, ret, length, map;
    std::getline(ss, episode, ','), std::getline(ss, start, ','), std::getline(ss, phase, ',');
    std::getline(ss, eps, ','), std::getline(ss, outcome, ','), std::getline(ss, ret, ',');
    std::getline(ss, length, ','), std::getline(ss, map, ',');
    const int64_t i = std::stoll(start);
    starts.insert(i);
    const int expected = i < 10 ? 1 : i < 30 ? 2 : 3;  // phase ends at 25% and 75% of 40
    EXPECT_EQ(std::stoi(phase), expected) << line;
    if (expected == 1) {
      EXPECT_EQ(map, "easy") << line;  // the widened easy room
    }
    EXPECT_NE(map, "open") << "the curriculum, not --maps, chooses the rooms";
    EXPECT_LE(std::stoi(length), 30);
    ++rows;
  }
  EXPECT_EQ(rows, 40);
  EXPECT_EQ(starts.size(), 40u) << "every start index used once";
  std::filesystem::remove_all(dir);
}

TEST(Trainer, RejectsBadSettings) {
  TrainSettings s;
  s.lr = std::nan("");
  EXPECT_THROW(validate(s), std::invalid_argument);
  TrainSettings t;
  t.envs = 0;
  EXPECT_THROW(validate(t), std::invalid_argument);
  TrainSettings u;
  u.ablation = "no-such";
  EXPECT_THROW(validate(u), std::invalid_argument);
}

/// Validation's forecast record: the summed greedy Q and discounted returns of a rollout
/// replayed by hand with the same network and world.
TEST(Trainer, GreedyRecordIsTheRolloutsQAndDiscountedReturn) {
  const auto dir = tempDir("greedy-record");
  const Map map = loadMap(openMapFile(dir));
  torch::manual_seed(5);
  QNetworkOptions o;
  o.inputs = kObservationSize * 3, o.hidden = 32, o.head = 16, o.actions = 40;
  QNetwork net(o);
  const ActionTable actions = goldenRatioActions();
  EnvSettings es;
  es.max_decisions = 30;
  const double gamma = 0.5;
  const GreedyRecord rec = greedyEpisodes(net, 3, actions, es, gamma, [&](int) { return map; },
                                          [](int i) { return validationSeed(i); }, 2);
  GreedyNetwork fast(net);
  FormationEnv env(es);
  FrameStack fs(3);
  double q_sum = 0, ret_sum = 0;
  int64_t decisions = 0, episodes = 0;
  std::vector<float> q(40);
  for (int i = 0; i < 2; ++i) {
    fs.reset(env.reset(map, validationSeed(i)));
    std::vector<double> r;
    for (bool done = false; !done;) {
      fast.qValues(fs.values().data(), 1, q.data());
      q_sum += *std::max_element(q.begin(), q.end());
      const StepResult st = env.step(actions.actions[fast.greedy(fs.values().data())]);
      fs.push(st.observation);
      r.push_back(st.reward);
      done = st.terminated || st.truncated;
    }
    for (size_t t = 0; t < r.size(); ++t)
      for (size_t k = t; k < r.size(); ++k) ret_sum += std::pow(gamma, double(k - t)) * r[k];
    decisions += static_cast<int64_t>(r.size());
    ++episodes;
  }
  int total = 0;
  for (int c : rec.outcomes) total += c;
  EXPECT_EQ(total, episodes);
  EXPECT_EQ(rec.decisions, decisions);
  EXPECT_NEAR(rec.q_sum, q_sum, 1e-6 * std::max(1.0, std::abs(q_sum)));
  EXPECT_NEAR(rec.return_sum, ret_sum, 1e-9 * std::max(1.0, std::abs(ret_sum)));
  EXPECT_NE(rec.return_sum, 0.0);
  std::filesystem::remove_all(dir);
}

/// A short training run on an open map must learn to reach the goal: the greedy policy succeeds
/// in most evaluation episodes, far above what the untrained network manages.
TEST(Trainer, LearnsToReachTheGoalOnASmallOpenMap) {
  const auto dir = tempDir("learn");
  const auto map_path = openMapFile(dir);
  TrainSettings s = tinySettings(map_path);
  s.episodes = 300;
  s.envs = 8;
  s.buffer = 20000;
  s.batch = 64;
  s.learning_starts = 500;
  s.hidden = 64;
  s.head = 32;
  s.eps_decay = 0.985;
  s.max_decisions = 80;
  const auto out = dir / "run";
  Trainer(s, out, false).run();
  LoadedModel m = loadModel(out / "model_last.pt");
  const Map map = loadMap(map_path);
  EnvSettings es;
  es.max_decisions = 80;
  const int trained = greedySuccesses(m.net, 3, m.info.actions, es, [&](int) { return map; },
                                      [](int i) { return validationSeed(i); }, 40);
  torch::manual_seed(99);
  QNetwork untrained(m.info.arch);
  const int baseline = greedySuccesses(untrained, 3, m.info.actions, es, [&](int) { return map; },
                                       [](int i) { return validationSeed(i); }, 40);
  EXPECT_GE(trained, 28) << "trained greedy policy reached the goal in " << trained << "/40";
  EXPECT_GT(trained, baseline + 10) << "untrained: " << baseline << "/40";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fb
