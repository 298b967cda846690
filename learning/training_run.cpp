// Trainer::run(): one training run of train_leader as a class whose methods are the steps of the
// loop (restore a checkpoint, open the logs, start the environments, step them while the learner
// updates, end episodes, validate, checkpoint, finish).
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "learning/checkpoint_io.hpp"
#include "learning/diagnostics.hpp"
#include "learning/n_step.hpp"
#include "learning/frame_stack.hpp"
#include "learning/gemm.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "learning/trainer.hpp"
#include "learning/throughput.hpp"
#include "learning/worker.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace fb {
namespace {

std::atomic<bool> g_stop{false};

std::string rngText(const std::mt19937_64& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

torch::Tensor textTensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())}, torch::kUInt8).clone();
}

std::string readText(torch::serialize::InputArchive& ar, const std::string& key) {
  const torch::Tensor t = readChecked(ar, key, torch::kUInt8);
  return std::string(reinterpret_cast<const char*>(t.data_ptr<uint8_t>()), t.numel());
}

torch::Tensor rngTensor(const std::mt19937_64& r) { return textTensor(rngText(r)); }
void readRng(torch::serialize::InputArchive& ar, const std::string& key, std::mt19937_64& r) {
  std::istringstream in(readText(ar, key));
  in >> r;
  if (!in) throw CheckpointError("checkpoint entry '" + key + "' is not a generator state");
}

/// A float64 entry as a vector; nullopt for an entry that older checkpoints lack.
std::optional<std::vector<double>> tryReadDoubles(torch::serialize::InputArchive& ar, const std::string& key) {
  torch::Tensor t;
  if (!tryReadChecked(ar, key, torch::kFloat64, t)) return std::nullopt;
  return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}
/// The same for an entry every checkpoint has, of `numel` elements where that is not negative.
std::vector<double> readDoubles(torch::serialize::InputArchive& ar, const std::string& key, int64_t numel = -1) {
  const torch::Tensor t = readChecked(ar, key, torch::kFloat64, numel);
  return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}

Map resolveTrainingMap(const std::string& spec) {
  if (spec == "easy" || spec == "medium" || spec == "hard") return buildRoom(fixedRoom(spec));
  return loadMap(spec);
}

/// The settings, and the source version the run started with (a resumed run keeps it and adds
/// the versions it was resumed with, when they differ).
void writeSettings(const std::filesystem::path& path, const TrainSettings& s, bool resumed) {
  std::string started = sourceVersion(), resumed_with;
  if (resumed) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      auto value = [&](const std::string& key) { return line.substr(key.size() + 3, line.size() - key.size() - 4); };
      if (line.rfind("source-version: \"", 0) == 0) started = value("source-version");
      if (line.rfind("resumed-with: \"", 0) == 0) resumed_with = value("resumed-with");
    }
    const std::string now = sourceVersion();
    if (now != started && resumed_with.find(now) == std::string::npos)
      resumed_with += (resumed_with.empty() ? "" : " ") + now;
  }
  std::ostringstream y;
  for (const auto& [k, v] : settingsAsText(s)) y << k << ": \"" << v << "\"\n";
  y << "source-version: \"" << started << "\"\n";
  if (!resumed_with.empty()) y << "resumed-with: \"" << resumed_with << "\"\n";
  writeFileAtomically(path, y.str());
}

std::string fmtDuration(double s) {
  std::ostringstream os;
  const int m = static_cast<int>(s / 60);
  if (m >= 60) os << m / 60 << "h" << std::setw(2) << std::setfill('0') << m % 60 << "m";
  else os << m << "m" << std::setw(2) << std::setfill('0') << static_cast<int>(s) % 60 << "s";
  return os.str();
}

struct Slot {
  std::unique_ptr<FormationEnv> env;
  FrameStack stack;
  int64_t index = 0;
  double eps = 1.0, ret = 0.0;
  int phase = 0, length = 0;
  std::string map_name;
  std::string curriculum_rng;  ///< the curriculum generator before this episode's draw (re-derives its map)
  NStepQueue nstep{1, 0.99};    ///< this environment's steps waiting to become n-step transitions
};

/// A slot's episode in flight, so that a resumed run continues it instead of dropping it.
void writeSlot(torch::serialize::OutputArchive& ar, int i, const Slot& sl) {
  const std::string k = "slot" + std::to_string(i) + "_";
  const std::vector<double> env = sl.env->saveState();
  ar.write(k + "env", torch::tensor(env, torch::kFloat64));
  std::vector<float> st = sl.stack.values();
  ar.write(k + "stack", torch::from_blob(st.data(), {static_cast<int64_t>(st.size())}).clone());
  ar.write(k + "meta", torch::tensor({sl.index, int64_t{sl.phase}, int64_t{sl.length}}, torch::kInt64));
  ar.write(k + "acc", torch::tensor({sl.eps, sl.ret}, torch::kFloat64));
  ar.write(k + "crng", textTensor(sl.curriculum_rng));
  ar.write(k + "nstep", torch::tensor(sl.nstep.state(), torch::kFloat64));
}

/// Reads what writeSlot wrote; `map_of` re-derives the episode's map from the slot.
void readSlot(torch::serialize::InputArchive& ar, int i, Slot& sl, int actions, const std::function<Map(Slot&)>& map_of) {
  const std::string k = "slot" + std::to_string(i) + "_";
  const std::vector<double> env = readDoubles(ar, k + "env");
  const torch::Tensor st = readChecked(ar, k + "stack", torch::kFloat32, sl.stack.size());
  const torch::Tensor meta = readChecked(ar, k + "meta", torch::kInt64, 3);
  const std::vector<double> acc = readDoubles(ar, k + "acc", 2);
  sl.curriculum_rng = readText(ar, k + "crng");
  auto m = meta.accessor<int64_t, 1>();
  sl.index = wholeIn(static_cast<double>(m[0]), 0, kMaxStreamIndex, k + "index");
  sl.phase = static_cast<int>(wholeIn(static_cast<double>(m[1]), 0, 3, k + "phase"));
  sl.length = static_cast<int>(wholeIn(static_cast<double>(m[2]), 0, 1 << 30, k + "length"));
  sl.eps = acc[0], sl.ret = acc[1];
  if (!(sl.eps >= 0 && sl.eps <= 1) || !std::isfinite(sl.ret)) throw CheckpointError("checkpoint: " + k + " epsilon or return out of range");
  const Map map = map_of(sl);
  sl.map_name = map.name;
  sl.env->restoreState(map, env);
  sl.stack.restore(std::vector<float>(st.data_ptr<float>(), st.data_ptr<float>() + st.numel()));
  if (const auto q = tryReadDoubles(ar, k + "nstep"))  // absent from checkpoints before n-step returns: nothing queued
    sl.nstep.restore(*q, sl.stack.size(), actions);
}

/// The training settings a model file records: all but the session controls (time limits, threads,
/// kept snapshots), which do not change the network, so an interrupted and resumed run saves the
/// same bytes, and a run that keeps its validated networks saves the same model_best.pt.
std::map<std::string, std::string> modelSettings(const TrainSettings& s) {
  auto m = settingsAsText(s);
  m.erase("max-minutes");
  m.erase("checkpoint-minutes");
  m.erase("stop-after");
  m.erase("hold-at-stop");
  m.erase("update-threads");
  m.erase("keep-validated");
  return m;
}

/// One run of train_leader: the agent, the replay buffer, the environments in flight, the logs
/// and the counters that a checkpoint holds, with the steps of the loop as methods.
class TrainingRun {
 public:
  TrainingRun(const TrainSettings& s, const std::filesystem::path& out, bool resume);
  TrainSummary run();
  /// Reads the checkpoint and restores the run and its episodes in flight; throws CheckpointError.
  void resumeState(torch::serialize::InputArchive& saved);

 private:
  using Clock = std::chrono::steady_clock;
  double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  void restore(torch::serialize::InputArchive& saved);
  void openLogs();
  void startSlots(torch::serialize::InputArchive& saved);
  void startEpisode(Slot& sl);
  Map mapOf(Slot& sl);
  /// One step of every environment while the learner updates; returns the episodes that ended.
  std::vector<std::pair<int, Outcome>> vectorStep();
  /// The learner's part of a vector step: the last step's transitions into replay, the updates,
  /// the weight average, and the next actor network packed from the online one.
  void learnerJob(double beta, double lr);
  /// Slot i's step with the greedy action `greedy` (or epsilon's random one).
  void actorStep(int i, std::vector<std::pair<int, Outcome>>& ended, int greedy);
  /// Adds the last vector step's transitions to replay: in the learner's job, or on the main thread
  /// while the learner is idle (before learning starts, and before a validation or a checkpoint).
  void addPending();
  bool learning() const;
  /// The network the run validates and saves: the weight average with --average-tau, else the
  /// online network.
  QNetwork& kept() { return s_.average_tau > 0 ? average_ : agent_.online(); }
  /// Logs the ended episodes and starts new ones; true when a validation is due.
  bool endEpisodes(const std::vector<std::pair<int, Outcome>>& ended);
  void validateNow();
  void checkpoint();
  /// --hold-at-stop: checkpoint, say so on stderr, and wait until a signal asks the run to stop.
  void holdForSignal();
  void progressLine(double now);
  /// What throughput.csv is computed from, as of now.
  ThroughputCounters counters() const {
    return {prior_wall_ + seconds(), completed_, updates_, transitions_, learner_busy_s_, actor_busy_s_};
  }
  TrainSummary finish();

  const TrainSettings& s_;
  const std::filesystem::path out_;
  const bool resume_;
  const std::filesystem::path ckpt_, csv_path_, val_path_, diag_path_;
  const Clock::time_point t0_ = Clock::now();
  const AgentDesign d_;
  const EnvSettings es_;
  DqnAgent agent_;
  QNetwork helper_;           ///< a copy of the validated network for validation's second thread
  QNetwork average_;          ///< with --average-tau: the average of the online network's weights
  /// The actor's forward pass: the online network as of the last learning step, and the buffer
  /// the learner packs the next one into while the actor steps (swapped once the learner is done).
  GreedyNetwork actor_fast_, actor_next_;
  std::unique_ptr<ReplayBuffer> replay_;
  const uint64_t base_;
  std::mt19937_64 sample_rng_, action_rng_, curriculum_rng_;
  CurriculumSettings cs_;
  const Map fixed_map_;
  const ModelInfo info_;

  int64_t completed_ = 0, vector_steps_ = 0, updates_ = 0, transitions_ = 0, started_ = 0;
  TrainSummary sum_;
  double prior_wall_ = 0.0, last_ckpt_ = 0.0, last_progress_ = -100.0, last_loss_ = 0.0, last_q_ = 0.0;
  std::deque<uint8_t> recent_;
  int64_t csv_bytes_ = 0, val_bytes_ = 0, diag_bytes_ = 0;
  bool diag_resumed_ = false;  ///< the checkpoint holds diagnostics to continue
  bool resumed_slots_ = false; ///< the checkpoint holds the episodes in flight of this very run
  int64_t resumed_started_ = 0;
  int64_t last_validation_ = -1;  ///< the episode count of this session's last validation
  int64_t start_updates_ = 0, start_completed_ = 0, start_transitions_ = 0;
  double learner_busy_s_ = 0.0, actor_busy_s_ = 0.0;  ///< this session's time in the learner's jobs and the actor's steps
  ThroughputLog throughput_;
  LearnerDiagnostics diag_;
  std::ofstream csv_, val_, diag_csv_;
  std::vector<Slot> slots_;
  Worker learner_;
  /// The transitions of one vector step: the n-step transitions it completed, the slot of each,
  /// and the stacks after the step (each transition's next state is its slot's).
  struct StepTransitions {
    std::vector<NStepQueue::Ready> ready;
    std::vector<int> slot;
    std::vector<float> next;
  };
  std::vector<float> obs_batch_;  ///< the actor's batch
  StepTransitions stepping_;      ///< what the actor's step in progress completes
  StepTransitions pending_;       ///< the last step's, not yet in replay (the next learner job adds them)
  std::uniform_real_distribution<double> u01_{0.0, 1.0};
  std::uniform_int_distribution<int> any_action_;
};

std::unique_ptr<ReplayBuffer> makeReplay(const TrainSettings& s, const AgentDesign& d) {
  if (d.prioritized) return std::make_unique<PrioritizedReplay>(s.buffer, d.net.inputs, s.per_alpha, s.per_eps, s.per_td_clip);
  return std::make_unique<UniformReplay>(s.buffer, d.net.inputs);
}

CurriculumSettings curriculumOf(const TrainSettings& s) {
  CurriculumSettings cs;
  cs.phase1_end = s.phase1_end, cs.phase2_end = s.phase2_end, cs.phase1_pair_collision_m = s.phase1_pair_collision;
  cs.family = curriculumFamily(s.layouts);
  return cs;
}

/// The learner's settings. By default its update runs on two threads where the machine has two
/// cores: the actor's step is short beside an update (the update's result does not depend on its
/// threads).
AgentSettings agentSettings(const TrainSettings& s) {
  AgentSettings a{s.gamma, s.lr, s.grad_clip, s.tau, s.double_dqn, s.huber_delta, s.n_step > 1};
  a.update_threads = s.update_threads > 0 ? static_cast<int>(s.update_threads)
                                          : (std::thread::hardware_concurrency() > 1 ? 2 : 1);
  a.learner = s.learner == "torch" ? Learner::kTorch : Learner::kNative;
  a.gemm = parseGemm(s.gemm);
  return a;
}

/// The network initialisation draws from LibTorch's generator: seeded before the agent exists.
AgentDesign seededDesign(const TrainSettings& s) {
  torch::manual_seed(static_cast<uint64_t>(s.seed));
  return designFor(s);
}

TrainingRun::TrainingRun(const TrainSettings& s, const std::filesystem::path& out, bool resume)
    : s_(s), out_(out), resume_(resume), ckpt_(out / "checkpoint.pt"), csv_path_(out / "training.csv"),
      val_path_(out / "validation.csv"), diag_path_(out / "diagnostics.csv"), d_(seededDesign(s)), es_(envSettingsFor(s, d_)),
      agent_(d_.net, agentSettings(s)), helper_(d_.net), average_(d_.net),
      replay_(makeReplay(s, d_)), base_(static_cast<uint64_t>(s.seed)), sample_rng_(streamSeed(Stream::kTrainingRng, base_, 1)),
      action_rng_(streamSeed(Stream::kTrainingRng, base_, 2)),
      curriculum_rng_(streamSeed(Stream::kTrainingRng, base_, 3)), cs_(curriculumOf(s)),
      fixed_map_(s.curriculum ? Map{} : resolveTrainingMap(s.maps)),
      info_{d_.net, d_.features, d_.stack, d_.actions, parseAblations(s.ablation), modelSettings(s), "", es_.guidance,
            es_.sensing} {
  copyWeights(agent_.online(), average_);
  actor_fast_.load(agent_.online());
  any_action_ = std::uniform_int_distribution<int>(0, d_.actions.size() - 1);
  const size_t n = static_cast<size_t>(s.envs), in = static_cast<size_t>(d_.net.inputs);
  obs_batch_.resize(n * in), stepping_.next.resize(n * in), pending_.next.resize(n * in);
}

/// A network's or optimizer's archive inside the checkpoint as one byte tensor, so that the
/// checkpoint is a flat table of tensors (each checked as it is read).
template <class F>
torch::Tensor archiveBytes(F&& save) {
  torch::serialize::OutputArchive a;
  save(a);
  std::ostringstream os;
  a.save_to(os);
  return textTensor(os.str());
}
void readArchive(torch::serialize::InputArchive& saved, const std::string& key, torch::serialize::InputArchive& a) {
  std::istringstream in(readText(saved, key));
  a.load_from(in);
}

/// Loads a network's archive into `m`, refusing a loaded tensor of another layout.
template <class M>
void loadModule(torch::serialize::InputArchive& saved, const std::string& key, M& m) {
  torch::serialize::InputArchive a;
  readArchive(saved, key, a);
  const ModuleLayout before = layoutOf(*m);
  m->load(a);
  if (!hasLayout(*m, before)) throw CheckpointError("checkpoint network '" + key + "' has another shape or type");
}

void TrainingRun::restore(torch::serialize::InputArchive& saved) {
  namespace fs = std::filesystem;
  loadModule(saved, "online", agent_.online());
  loadModule(saved, "target", agent_.target());
  torch::serialize::InputArchive a_opt;
  readArchive(saved, "optimizer", a_opt);
  agent_.optimizer().load(a_opt);
  if (!adamStateFits(agent_.optimizer())) throw CheckpointError("checkpoint optimizer state does not fit the network");
  replay_->load(saved);
  if (!replay_->validContents(static_cast<int64_t>(d_.actions.size()), static_cast<int>(s_.n_step)))
    throw CheckpointError("checkpoint replay buffer holds an action, step count or flag out of range");
  const torch::Tensor c = readChecked(saved, "counters", torch::kInt64, 7);
  const std::vector<double> sa = readDoubles(saved, "scores", 3);
  const torch::Tensor rc = readChecked(saved, "recent", torch::kUInt8);
  auto ca = c.accessor<int64_t, 1>();
  for (int i = 0; i < 7; ++i)
    if (ca[i] < (i == 6 ? -1 : 0)) throw CheckpointError("checkpoint: a negative counter");
  completed_ = ca[0], vector_steps_ = ca[1], updates_ = ca[2], transitions_ = ca[3];
  csv_bytes_ = ca[4], val_bytes_ = ca[5], sum_.best_episode = ca[6];
  if (completed_ > kMaxEpisodes || sum_.best_episode > completed_) throw CheckpointError("checkpoint: episode counters out of range");
  std::error_code ec;
  if (completed_ > 0 && (csv_bytes_ > static_cast<int64_t>(fs::file_size(csv_path_, ec)) ||
                         val_bytes_ > static_cast<int64_t>(fs::file_size(val_path_, ec))))
    throw CheckpointError("checkpoint: its logs are shorter than it recorded (training.csv or validation.csv)");
  sum_.best_score = sa[0], sum_.last_score = sa[1], prior_wall_ = sa[2];
  if (!(prior_wall_ >= 0) || !std::isfinite(prior_wall_)) throw CheckpointError("checkpoint: a wall time out of range");
  if (rc.numel() > 500) throw CheckpointError("checkpoint: more than 500 recent outcomes");
  for (int64_t i = 0; i < rc.numel(); ++i) recent_.push_back(rc.data_ptr<uint8_t>()[i] != 0);
  readRng(saved, "rng_sample", sample_rng_);
  readRng(saved, "rng_action", action_rng_);
  readRng(saved, "rng_curriculum", curriculum_rng_);
  actor_fast_.load(agent_.online());
  const std::vector<std::string> keys = saved.keys();
  if (s_.average_tau > 0 && std::count(keys.begin(), keys.end(), "average"))
    loadModule(saved, "average", average_);
  else copyWeights(agent_.online(), average_);  // a checkpoint without it: the average starts here
  torch::Tensor shape, st;
  resumed_slots_ = tryReadChecked(saved, "shape", torch::kInt64, shape, 2) && shape[0].item<int64_t>() == s_.envs &&
                   shape[1].item<int64_t>() == s_.episodes;
  resumed_started_ = tryReadChecked(saved, "started", torch::kInt64, st, 1) ? st.item<int64_t>() : completed_;
  if (resumed_started_ < completed_ || static_cast<uint64_t>(resumed_started_) > kMaxStreamIndex) throw CheckpointError("checkpoint: started episodes out of range");
  if (!resumed_slots_)
    std::cerr << "train_leader: --envs or --episodes differs from the checkpoint's run; new episodes start from index "
              << resumed_started_ << " (a continuation, not an exact replay)\n";
  torch::Tensor db;
  std::optional<std::vector<double>> ds;
  if (tryReadChecked(saved, "diagnostics_bytes", torch::kInt64, db, 1) && (ds = tryReadDoubles(saved, "diagnostics")) &&
      fs::exists(diag_path_)) {
    diag_.restore(*ds);
    diag_bytes_ = db.item<int64_t>();
    if (diag_bytes_ < 0 || diag_bytes_ > static_cast<int64_t>(fs::file_size(diag_path_, ec)))
      throw CheckpointError("checkpoint: diagnostics.csv is shorter than it recorded");
    diag_resumed_ = true;
  }
  std::cerr << "train_leader: resuming " << out_.string() << " from its checkpoint at episode " << completed_ << " ("
            << replay_->size() << " transitions in replay, " << updates_ << " updates)\n";
}

void TrainingRun::openLogs() {
  namespace fs = std::filesystem;
  const bool append = resume_ && completed_ > 0;
  std::error_code ec;
  if (append) {  // drop what was written after the checkpoint
    fs::resize_file(csv_path_, csv_bytes_, ec);
    fs::resize_file(val_path_, val_bytes_, ec);
    if (diag_resumed_) fs::resize_file(diag_path_, diag_bytes_, ec);
  }
  const bool diag_append = append && diag_resumed_;  // a checkpoint from before diagnostics starts the file anew
  csv_.open(csv_path_, append ? std::ios::app : std::ios::trunc);
  val_.open(val_path_, append ? std::ios::app : std::ios::trunc);
  diag_csv_.open(diag_path_, diag_append ? std::ios::app : std::ios::trunc);
  if (!csv_ || !val_ || !diag_csv_) throw std::runtime_error(out_.string() + ": cannot write the training logs");
  if (!append) {
    csv_ << "episode,start_index,phase,epsilon,outcome,return,length,map\n";
    val_ << "episode,hard_success,generalization_success,score,best\n";
  }
  if (!diag_append) diag_csv_ << LearnerDiagnostics::kHeader << "\n";
  throughput_.open(out_ / "throughput.csv", append, counters());
  writeSettings(out_ / "settings.yaml", s_, append);
}

void TrainingRun::startEpisode(Slot& sl) {
  sl.index = started_++;
  Map map;
  double d_coll = 0.5;
  sl.curriculum_rng = rngText(curriculum_rng_);
  if (s_.curriculum) {
    EpisodeConfig cfg = curriculumEpisode(cs_, sl.index, s_.episodes, curriculum_rng_);
    sl.phase = cfg.phase;
    d_coll = cfg.d_collision_m;
    map = std::move(cfg.map);
  } else {
    sl.phase = 0;
    map = fixed_map_;
  }
  sl.env->setPairCollisionDistance(d_coll);
  sl.map_name = map.name;
  sl.stack.reset(sl.env->reset(map, streamSeed(Stream::kTrainingStart, base_, static_cast<uint64_t>(sl.index))));
  sl.eps = epsilonForEpisode(s_, sl.index);
  sl.ret = 0.0;
  sl.length = 0;
}

Map TrainingRun::mapOf(Slot& sl) {
  if (!s_.curriculum) return fixed_map_;
  std::mt19937_64 r;
  std::istringstream(sl.curriculum_rng) >> r;
  EpisodeConfig cfg = curriculumEpisode(cs_, sl.index, s_.episodes, r);
  sl.env->setPairCollisionDistance(cfg.d_collision_m);
  return cfg.map;
}

void TrainingRun::startSlots(torch::serialize::InputArchive& saved) {
  started_ = completed_;
  slots_.resize(static_cast<size_t>(s_.envs));
  for (auto& sl : slots_) {
    sl.env = std::make_unique<FormationEnv>(es_);
    sl.stack = FrameStack(d_.stack, d_.features);
    sl.nstep = NStepQueue(static_cast<int>(s_.n_step), s_.gamma);
  }
  if (resume_) started_ = std::max(started_, resumed_started_);
  if (!resumed_slots_) {
    for (auto& sl : slots_) startEpisode(sl);
    return;
  }
  for (size_t i = 0; i < slots_.size(); ++i) {
    readSlot(saved, static_cast<int>(i), slots_[i], static_cast<int>(d_.actions.size()), [this](Slot& sl) { return mapOf(sl); });
    if (slots_[i].env->outcome() != Outcome::kRunning) startEpisode(slots_[i]);  // ended with the run
  }
}

void TrainingRun::validateNow() {
  const int ve = static_cast<int>(s_.validation_episodes);
  const Map hard = buildRoom(fixedRoom("hard"));
  addPending();  // the replay size it logs counts the last step's transitions
  QNetwork& validated = kept();
  copyWeights(validated, helper_);
  GreedyRecord hard_out, gen_out;
  Worker side;
  side.post([&] {
    hard_out = greedyEpisodes(helper_, d_.stack, d_.actions, es_, s_.gamma, [&](int) { return hard; },
                              [](int i) { return validationSeed(i); }, ve);
  });
  gen_out = greedyEpisodes(validated, d_.stack, d_.actions, es_, s_.gamma,
                           [&](int i) { return validationMap(cs_.family, streamSeed(Stream::kValidationMap, 0, static_cast<uint64_t>(i))); },
                           [](int i) { return streamSeed(Stream::kValidationStart, 0, static_cast<uint64_t>(i)); }, ve);
  side.wait();
  last_validation_ = completed_;
  const int hard_ok = hard_out.outcomes[static_cast<size_t>(Outcome::kSuccess)];
  const int gen_ok = gen_out.outcomes[static_cast<size_t>(Outcome::kSuccess)];
  const double hr = double(hard_ok) / ve, gr = double(gen_ok) / ve, score = 0.5 * (hr + gr);
  sum_.last_score = score;
  const bool best = score > sum_.best_score;
  const std::string model = s_.keep_validated || best ? modelFileBytes(validated, info_) : std::string();
  if (s_.keep_validated) {
    std::filesystem::create_directories(out_ / "validated");
    writeFileAtomically(out_ / "validated" / ("episode-" + std::to_string(completed_) + ".pt"), model);
  }
  if (best) {
    sum_.best_score = score;
    sum_.best_episode = completed_;
    writeFileAtomically(out_ / "model_best.pt", model);
    last_ckpt_ = -1e18;  // checkpoint now, so a resumed run knows this best score
  }
  val_ << completed_ << "," << hr << "," << gr << "," << score << "," << (best ? 1 : 0) << "\n";
  val_.flush();
  diag_csv_ << diag_.closeInterval(completed_, updates_, slots_[0].phase, epsilonForEpisode(s_, started_),
                                   perBeta(s_, double(completed_) / double(s_.episodes)),
                                   static_cast<int64_t>(replay_->size()), hard_out, gen_out)
            << "\n";
  diag_csv_.flush();
  std::cerr << "\ntrain_leader: validation at episode " << completed_ << ": hard " << 100 * hr << "%, "
            << familyValidationName(cs_.family) << " " << 100 * gr << "%"
            << (best ? " (best so far, saved model_best.pt)" : "") << "\n";
}

void TrainingRun::checkpoint() {
  namespace fs = std::filesystem;
  addPending();
  csv_.flush();
  val_.flush();
  diag_csv_.flush();
  torch::serialize::OutputArchive ar;
  ar.write("online", archiveBytes([&](auto& a) { agent_.online()->save(a); }));
  ar.write("target", archiveBytes([&](auto& a) { agent_.target()->save(a); }));
  ar.write("optimizer", archiveBytes([&](auto& a) { agent_.optimizer().save(a); }));
  if (s_.average_tau > 0) ar.write("average", archiveBytes([&](auto& a) { average_->save(a); }));
  replay_->save(ar);
  ar.write("counters", torch::tensor({completed_, vector_steps_, updates_, transitions_,
                                      static_cast<int64_t>(fs::file_size(csv_path_)),
                                      static_cast<int64_t>(fs::file_size(val_path_)), sum_.best_episode},
                                     torch::kInt64));
  ar.write("scores", torch::tensor({sum_.best_score, sum_.last_score, prior_wall_ + seconds()}, torch::kFloat64));
  std::vector<uint8_t> r(recent_.begin(), recent_.end());
  ar.write("recent", torch::from_blob(r.data(), {static_cast<int64_t>(r.size())}, torch::kUInt8).clone());
  ar.write("rng_sample", rngTensor(sample_rng_));
  ar.write("rng_action", rngTensor(action_rng_));
  ar.write("rng_curriculum", rngTensor(curriculum_rng_));
  ar.write("started", torch::tensor({started_}, torch::kInt64));
  ar.write("diagnostics_bytes", torch::tensor({static_cast<int64_t>(fs::file_size(diag_path_))}, torch::kInt64));
  const std::vector<double> ds = diag_.state();
  ar.write("diagnostics", torch::tensor(ds, torch::kFloat64));
  ar.write("shape", torch::tensor({static_cast<int64_t>(slots_.size()), s_.episodes}, torch::kInt64));
  for (size_t i = 0; i < slots_.size(); ++i) writeSlot(ar, static_cast<int>(i), slots_[i]);
  saveCheckpoint(ar, ckpt_);
}

void TrainingRun::addPending() {
  const int64_t in_dim = d_.net.inputs;
  for (size_t k = 0; k < pending_.ready.size(); ++k) {
    const NStepQueue::Ready& t = pending_.ready[k];
    replay_->add(t.obs.data(), t.action, t.reward, &pending_.next[pending_.slot[k] * in_dim], t.terminated, t.steps);
  }
  pending_.ready.clear(), pending_.slot.clear();
}

bool TrainingRun::learning() const {
  return s_.updates_per_step > 0 && replay_->size() >= s_.learning_starts;
}

void TrainingRun::learnerJob(double beta, double lr) {
  const Clock::time_point t0 = Clock::now();
  addPending();  // the last step's transitions enter replay before this step's samples, as they always did
  agent_.setLearningRate(lr);
  for (int64_t k = 0; k < s_.updates_per_step; ++k) {
    ReplayBatch b = replay_->sample(static_cast<int>(s_.batch), sample_rng_, beta);
    UpdateStats st = agent_.update(b);
    replay_->updatePriorities(b.indices, st.td_abs);
    diag_.add(st);
    last_loss_ = st.loss;
    last_q_ = st.mean_q;
  }
  if (s_.average_tau > 0)  // the same as one Polyak step per update of this vector step
    polyakUpdate(agent_.online(), average_, 1.0 - std::pow(1.0 - s_.average_tau, double(s_.updates_per_step)));
  actor_next_.load(agent_.online());
  learner_busy_s_ += std::chrono::duration<double>(Clock::now() - t0).count();  // read by the main thread after wait()
}

void TrainingRun::actorStep(int i, std::vector<std::pair<int, Outcome>>& ended, int greedy) {
  const int64_t in_dim = d_.net.inputs;
  Slot& sl = slots_[i];
  const int a = u01_(action_rng_) < sl.eps ? any_action_(action_rng_) : greedy;
  const StepResult r = sl.env->step(d_.actions.actions[a]);
  const bool over = r.terminated || r.truncated;
  sl.nstep.push(sl.stack.values().data(), static_cast<int>(in_dim), a, r.reward, over, storedAsTerminal(r),
                stepping_.ready);
  stepping_.slot.resize(stepping_.ready.size(), i);
  sl.stack.push(r.observation);
  std::copy(sl.stack.values().begin(), sl.stack.values().end(), stepping_.next.begin() + i * in_dim);
  sl.ret += r.reward;
  ++sl.length;
  if (over) ended.push_back({i, r.outcome});
}

std::vector<std::pair<int, Outcome>> TrainingRun::vectorStep() {
  const int n = static_cast<int>(slots_.size());
  const int64_t in_dim = d_.net.inputs;
  if (!learning()) addPending();  // before learning starts the main thread adds them, and counts them
  const bool learn = learning();
  const double beta = perBeta(s_, double(completed_) / double(s_.episodes));
  const double lr = learningRate(s_, double(completed_) / double(s_.episodes));
  if (learn) learner_.post([this, beta, lr] { learnerJob(beta, lr); });
  // Actor: one step of every environment with epsilon-greedy actions of the actor's network.
  const Clock::time_point t0 = Clock::now();
  for (int i = 0; i < n; ++i)
    std::copy(slots_[i].stack.values().begin(), slots_[i].stack.values().end(), obs_batch_.begin() + i * in_dim);
  const std::vector<int> greedy = actor_fast_.greedy(obs_batch_.data(), n);
  std::vector<std::pair<int, Outcome>> ended;
  for (int i = 0; i < n; ++i) actorStep(i, ended, greedy[i]);
  actor_busy_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
  if (learn) learner_.wait();
  std::swap(pending_, stepping_);  // the learner has added the old pending ones: stepping_ is empty
  transitions_ += n;
  ++vector_steps_;
  if (learn) {
    updates_ += s_.updates_per_step;
    std::swap(actor_fast_, actor_next_);
  }
  return ended;
}

bool TrainingRun::endEpisodes(const std::vector<std::pair<int, Outcome>>& ended) {
  bool validate_due = false;
  for (auto [i, outcome] : ended) {
    Slot& sl = slots_[i];
    ++completed_;
    csv_ << completed_ << "," << sl.index << "," << sl.phase << "," << sl.eps << "," << outcomeName(outcome) << ","
         << sl.ret << "," << sl.length << "," << sl.map_name << "\n";
    recent_.push_back(outcome == Outcome::kSuccess);
    if (recent_.size() > 500) recent_.pop_front();
    if (s_.validate_every > 0 && completed_ % s_.validate_every == 0) validate_due = true;
    if (completed_ < s_.episodes) startEpisode(sl);
  }
  return validate_due;
}

void TrainingRun::progressLine(double now) {
  static const bool tty = isatty(STDERR_FILENO);
  if (now - last_progress_ < (tty ? 1.0 : 30.0)) return;
  last_progress_ = now;
  const double succ = recent_.empty() ? 0.0 : 100.0 * std::count(recent_.begin(), recent_.end(), 1) / recent_.size();
  const double rate = now > 0 ? (completed_ - start_completed_) / now : 0.0;
  const double eta = rate > 0 ? (s_.episodes - completed_) / rate : 0.0;
  std::ostringstream line;
  line << "train_leader: ep " << completed_ << "/" << s_.episodes << " phase " << slots_[0].phase << " eps " << std::fixed
       << std::setprecision(3) << epsilonForEpisode(s_, started_) << " success " << std::setprecision(1) << succ
       << "% (last " << recent_.size() << ") " << std::setprecision(0)
       << (updates_ - start_updates_) / std::max(now, 1e-9) << " upd/s "
       << (transitions_ - start_transitions_) / std::max(now, 1e-9) << " dec/s loss " << std::setprecision(3) << last_loss_
       << " Q " << std::setprecision(1) << last_q_ << " ETA " << fmtDuration(eta);
  std::cerr << (tty ? "\r" : "") << line.str() << (tty ? "   " : "\n") << std::flush;
}

TrainSummary TrainingRun::finish() {
  sum_.episodes_done = completed_;
  sum_.finished = completed_ >= s_.episodes;
  // The last network is validated once when the run ends, unless the loop's last step just did
  // (the run finished in this session, so that validation is this session's); resuming a finished
  // run changes nothing and validates nothing again.
  const bool ended_now = start_completed_ < s_.episodes;
  if (sum_.finished && ended_now && last_validation_ != completed_) validateNow();
  QNetwork& last = kept();
  saveModel(out_ / "model_last.pt", last, info_);
  if (s_.average_tau > 0) saveModel(out_ / "model_last_online.pt", agent_.online(), info_);
  if (sum_.best_score < 0) saveModel(out_ / "model_best.pt", last, info_);
  checkpoint();
  throughput_.sample(counters(), /*force=*/true);
  sum_.wall_s = prior_wall_ + seconds();
  std::cerr << "\ntrain_leader: " << (sum_.finished ? "finished" : "stopped") << " at episode " << completed_ << " after "
            << fmtDuration(sum_.wall_s) << " of training; checkpoint and model_last.pt written to " << out_.string() << "\n";
  return sum_;
}

TrainSummary TrainingRun::run() {
  namespace fs = std::filesystem;
  torch::serialize::InputArchive saved;  // the checkpoint, read once; its slots are restored below
  const bool from_checkpoint = resume_ && fs::exists(ckpt_);
  if (resume_ && !from_checkpoint) std::cerr << "train_leader: no checkpoint in " << out_.string() << "; starting a new run\n";
  if (from_checkpoint) resumeState(saved);
  else startSlots(saved);
  openLogs();
  start_updates_ = updates_, start_completed_ = completed_, start_transitions_ = transitions_;
  while (completed_ < s_.episodes) {
    if (g_stop || (s_.max_minutes > 0 && seconds() >= 60.0 * s_.max_minutes)) break;
    if (s_.stop_after > 0 && completed_ >= s_.stop_after) {
      if (s_.hold_at_stop) holdForSignal();
      break;
    }
    if (endEpisodes(vectorStep())) validateNow();
    const double now = seconds();
    progressLine(now);
    throughput_.sample(counters());
    if (now - last_ckpt_ >= 60.0 * s_.checkpoint_minutes) {
      checkpoint();
      last_ckpt_ = now;
    }
  }
  return finish();
}

void TrainingRun::resumeState(torch::serialize::InputArchive& saved) {
  // Everything the checkpoint holds is read and checked before a log is touched.
  asCheckpointError(ckpt_.string(), [&] {
    loadCheckpoint(ckpt_, saved);
    restore(saved);
    startSlots(saved);
  });
}

void TrainingRun::holdForSignal() {
  checkpoint();
  std::cerr << "\ntrain_leader: holding at episode " << completed_ << " with its checkpoint written; waiting for a signal\n";
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace

void Trainer::requestStop() { g_stop = true; }

Trainer::Trainer(TrainSettings s, std::filesystem::path out, bool resume)
    : s_(std::move(s)), out_(std::move(out)), resume_(resume) {
  validate(s_);
  if (!s_.curriculum) {  // a training map no leader can finish is refused before anything is written
    ReferencePath path;
    const std::string why = mapInfeasibility(resolveTrainingMap(s_.maps), &path);
    if (!why.empty()) throw MapError(why);
  }
}


void Trainer::checkCheckpoint() {
  TrainingRun r(s_, out_, true);
  torch::serialize::InputArchive saved;
  r.resumeState(saved);
}

TrainSummary Trainer::run() {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (!fs::is_directory(out_)) throw std::runtime_error(out_.string() + ": cannot create the output folder");
  if (!resume_ && fs::exists(out_ / "checkpoint.pt"))
    throw std::invalid_argument(out_.string() + " already holds a training run; pass --resume or another --out");
  TrainingRun r(s_, out_, resume_);
  return r.run();
}

}  // namespace fb
