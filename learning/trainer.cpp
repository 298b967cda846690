#include "learning/trainer.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "learning/frame_stack.hpp"
#include "learning/diagnostics.hpp"
#include "learning/greedy_network.hpp"
#include "learning/model_file.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace fb {

std::vector<std::string> parseAblations(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  for (std::string a; std::getline(ss, a, ',');) {
    if (a.empty()) continue;
    if (std::find(kAblations.begin(), kAblations.end(), a) == kAblations.end())
      throw std::invalid_argument("unknown ablation '" + a +
                                  "' (known: no-dueling, no-per, no-stacking, no-golden-ratio, no-follower-safety)");
    if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  }
  return out;
}

std::vector<SettingField> settingFields(TrainSettings& s) {
  return {
      {"episodes", "training episodes (paper: 40,000)", &s.episodes},
      {"envs", "parallel environments (paper: 12)", &s.envs},
      {"seed", "seed of network init, exploration, replay and starts", &s.seed},
      {"curriculum", "three-phase curriculum with domain randomisation", &s.curriculum},
      {"maps", "training map without --curriculum: easy|medium|hard|FILE", &s.maps},
      {"layouts", "curriculum room family: paper (or spec: right-wall door, as the paper), varied (top-wall doors, rotated and mirrored rooms; validation on varied maps) or suite (phase 3 in scenario-suite rooms; validation on suite rooms)", &s.layouts},
      {"ablation", "comma-separated Table 2 switches: no-dueling, no-per, no-stacking, no-golden-ratio, no-follower-safety", &s.ablation},
      {"backend", "collision backend of the training world: bullet|fcl", &s.backend},
      {"guidance", "where the observation's waypoint points: gate (the next gate's midpoint, the paper's) or path (a point ahead on the map's reference path; progress along it); recorded in the model", &s.guidance},
      {"guidance-lookahead", "path guidance: how far ahead of the leader's progress the waypoint lies [m]", &s.guidance_lookahead},
      {"formation-cap", "the formation term's cap on |d_pair - d_des| [m]; the paper's 1 m stops charging a leader that outruns its follower", &s.formation_cap},
      {"guidance-margin", "path guidance: clearance the path keeps beyond the leader's radius where it can (else 0.1) [m]", &s.guidance_margin},
      {"gamma", "discount factor", &s.gamma},
      {"lr", "Adam learning rate", &s.lr},
      {"grad-clip", "gradient-norm clip", &s.grad_clip},
      {"tau", "Polyak rate of the target network", &s.tau},
      {"double-dqn", "double-DQN target (online argmax, target value); 0: the plain max of eq. 6", &s.double_dqn},
      {"buffer", "replay capacity (transitions)", &s.buffer},
      {"batch", "minibatch size", &s.batch},
      {"per-alpha", "PER prioritisation exponent", &s.per_alpha},
      {"per-beta-start", "PER importance correction at the start", &s.per_beta_start},
      {"per-beta-end", "PER importance correction at the end (annealed linearly)", &s.per_beta_end},
      {"per-eps", "added to |TD| before prioritising", &s.per_eps},
      {"per-td-clip", "|TD| is capped at this before prioritising (the Huber threshold)", &s.per_td_clip},
      {"eps-start", "initial exploration", &s.eps_start},
      {"eps-min", "minimum exploration", &s.eps_min},
      {"eps-decay", "epsilon multiplier per episode", &s.eps_decay},
      {"learning-starts", "transitions collected before the first update", &s.learning_starts},
      {"updates-per-step", "gradient updates per vector step", &s.updates_per_step},
      {"hidden", "trunk width", &s.hidden},
      {"head", "value/advantage head width", &s.head},
      {"phase1-end", "curriculum: end of phase 1 as a fraction of the episodes", &s.phase1_end},
      {"phase2-end", "curriculum: end of phase 2 as a fraction of the episodes", &s.phase2_end},
      {"phase1-pair-collision", "curriculum: pair-collision distance in phase 1 [m]", &s.phase1_pair_collision},
      {"validate-every", "greedy validation every this many episodes (0: never)", &s.validate_every},
      {"validation-episodes", "validation episodes per map set (hard, generalization)", &s.validation_episodes},
      {"checkpoint-minutes", "checkpoint interval [min]", &s.checkpoint_minutes},
      {"max-minutes", "stop cleanly with a checkpoint after this long [min]; 0: no limit", &s.max_minutes},
      {"max-decisions", "episode time limit [decisions]", &s.max_decisions},
  };
}

std::map<std::string, std::string> settingsAsText(const TrainSettings& s) {
  TrainSettings copy = s;
  std::map<std::string, std::string> out;
  for (auto& f : settingFields(copy)) {
    std::ostringstream os;
    std::visit([&](auto* p) {
      if constexpr (std::is_same_v<std::decay_t<decltype(*p)>, bool>) os << (*p ? "true" : "false");
      else if constexpr (std::is_same_v<std::decay_t<decltype(*p)>, double>) os << std::setprecision(17) << *p;
      else os << *p;
    }, f.value);
    out[f.name] = os.str();
  }
  return out;
}

void validate(const TrainSettings& s) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  TrainSettings copy = s;
  for (auto& f : settingFields(copy))
    if (auto* d = std::get_if<double*>(&f.value)) need(std::isfinite(**d), "--" + f.name + " must be a finite number");
  need(s.episodes >= 1, "--episodes must be at least 1");
  need(s.envs >= 1 && s.envs <= 256, "--envs must be in [1, 256]");
  need(s.seed >= 0, "--seed must be non-negative");
  need(s.gamma >= 0 && s.gamma <= 1, "--gamma must be in [0, 1]");
  need(s.lr > 0, "--lr must be positive");
  need(s.grad_clip > 0, "--grad-clip must be positive");
  need(s.tau > 0 && s.tau <= 1, "--tau must be in (0, 1]");
  need(s.buffer >= s.batch && s.buffer <= 10000000, "--buffer must be in [batch, 1e7]");
  need(s.batch >= 1, "--batch must be at least 1");
  need(s.per_alpha >= 0, "--per-alpha must be non-negative");
  need(s.per_beta_start >= 0 && s.per_beta_end >= 0, "--per-beta-* must be non-negative");
  need(s.per_eps > 0, "--per-eps must be positive");
  need(s.per_td_clip > 0, "--per-td-clip must be positive");
  need(s.eps_start >= 0 && s.eps_start <= 1 && s.eps_min >= 0 && s.eps_min <= 1, "--eps-start and --eps-min must be in [0, 1]");
  need(s.eps_decay > 0 && s.eps_decay <= 1, "--eps-decay must be in (0, 1]");
  need(s.learning_starts >= s.batch, "--learning-starts must be at least --batch");
  need(s.updates_per_step >= 0, "--updates-per-step must be non-negative");
  need(s.hidden >= 1 && s.head >= 1, "--hidden and --head must be positive");
  need(s.validate_every >= 0 && s.validation_episodes >= 1, "--validate-every must be >= 0 and --validation-episodes >= 1");
  need(s.checkpoint_minutes > 0, "--checkpoint-minutes must be positive");
  need(s.max_minutes >= 0, "--max-minutes must be non-negative");
  need(s.max_decisions >= 1, "--max-decisions must be at least 1");
  CurriculumSettings c;
  c.phase1_end = s.phase1_end, c.phase2_end = s.phase2_end, c.phase1_pair_collision_m = s.phase1_pair_collision;
  validate(c);
  parseAblations(s.ablation);
  need(s.layouts == "spec" || s.layouts == "paper" || s.layouts == "varied" || s.layouts == "suite",
       "--layouts must be paper (or spec), varied or suite");
  need(s.guidance == "gate" || s.guidance == "path", "--guidance must be gate or path");
  need(s.guidance_lookahead > 0 && s.guidance_lookahead <= 10, "--guidance-lookahead must be in (0, 10]");
  need(s.guidance_margin >= 0 && s.guidance_margin <= 1, "--guidance-margin must be in [0, 1]");
  need(s.formation_cap > 0 && s.formation_cap <= 20, "--formation-cap must be in (0, 20]");
  const auto names = collisionBackends();
  need(std::find(names.begin(), names.end(), s.backend) != names.end(), "--backend must be bullet or fcl");
}

AgentDesign designFor(const TrainSettings& s) {
  const auto ab = parseAblations(s.ablation);
  auto has = [&](const char* n) { return std::find(ab.begin(), ab.end(), n) != ab.end(); };
  AgentDesign d;
  d.stack = has("no-stacking") ? 1 : 3;
  d.prioritized = !has("no-per");
  d.actions = has("no-golden-ratio") ? evenlySpacedActions() : goldenRatioActions();
  d.follower_safety = !has("no-follower-safety");
  d.net.inputs = kObservationSize * d.stack;
  d.net.hidden = s.hidden;
  d.net.head = s.head;
  d.net.actions = d.actions.size();
  d.net.dueling = !has("no-dueling");
  return d;
}

double epsilonForEpisode(const TrainSettings& s, int64_t episode) {
  return std::max(s.eps_min, s.eps_start * std::pow(s.eps_decay, static_cast<double>(episode)));
}

double perBeta(const TrainSettings& s, double fraction) {
  return s.per_beta_start + (s.per_beta_end - s.per_beta_start) * std::clamp(fraction, 0.0, 1.0);
}

OutcomeCounts greedyOutcomes(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& es,
                             const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                             int episodes) {
  GreedyNetwork fast(net);  // the same decision path as the dqn controller of compare
  FormationEnv env(es);
  FrameStack fs(stack);
  OutcomeCounts counts{};
  for (int i = 0; i < episodes; ++i) {
    fs.reset(env.reset(map_for(i), seed_for(i)));
    for (;;) {
      const int a = fast.greedy(fs.values().data());
      const StepResult r = env.step(actions.actions[a]);
      fs.push(r.observation);
      if (r.terminated || r.truncated) {
        ++counts[static_cast<size_t>(r.outcome)];
        break;
      }
    }
  }
  return counts;
}

int greedySuccesses(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& es,
                    const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                    int episodes) {
  return greedyOutcomes(net, stack, actions, es, map_for, seed_for, episodes)[static_cast<size_t>(Outcome::kSuccess)];
}

namespace {

std::atomic<bool> g_stop{false};

/// A persistent helper thread that runs one posted job at a time.
class Worker {
 public:
  Worker() : thread_([this] { loop(); }) {}
  ~Worker() {
    {
      std::lock_guard<std::mutex> l(m_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void post(std::function<void()> job) {
    {
      std::lock_guard<std::mutex> l(m_);
      job_ = std::move(job);
      busy_ = true;
    }
    cv_.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> l(m_);
    done_cv_.wait(l, [&] { return !busy_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void loop() {
    configureThread();
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
      cv_.wait(l, [&] { return quit_ || (busy_ && job_); });
      if (quit_) return;
      auto job = std::move(job_);
      job_ = nullptr;
      l.unlock();
      try {
        job();
      } catch (...) {
        l.lock();
        error_ = std::current_exception();
        l.unlock();
      }
      l.lock();
      busy_ = false;
      done_cv_.notify_all();
    }
  }
  static void configureThread() { torch::set_num_threads(1); }
  std::mutex m_;
  std::condition_variable cv_, done_cv_;
  std::function<void()> job_;
  bool busy_ = false, quit_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

std::string rngText(const std::mt19937_64& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

torch::Tensor textTensor(const std::string& s) {
  return torch::from_blob(const_cast<char*>(s.data()), {static_cast<int64_t>(s.size())}, torch::kUInt8).clone();
}

std::string readText(torch::serialize::InputArchive& ar, const std::string& key) {
  torch::Tensor t;
  ar.read(key, t);
  return std::string(reinterpret_cast<const char*>(t.data_ptr<uint8_t>()), t.numel());
}

torch::Tensor rngTensor(const std::mt19937_64& r) { return textTensor(rngText(r)); }
void readRng(torch::serialize::InputArchive& ar, const std::string& key, std::mt19937_64& r) {
  std::istringstream(readText(ar, key)) >> r;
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
}

/// Reads what writeSlot wrote; `map_of` re-derives the episode's map from the slot.
void readSlot(torch::serialize::InputArchive& ar, int i, Slot& sl, const std::function<Map(Slot&)>& map_of) {
  const std::string k = "slot" + std::to_string(i) + "_";
  torch::Tensor env, st, meta, acc;
  ar.read(k + "env", env);
  ar.read(k + "stack", st);
  ar.read(k + "meta", meta);
  ar.read(k + "acc", acc);
  sl.curriculum_rng = readText(ar, k + "crng");
  auto m = meta.accessor<int64_t, 1>();
  sl.index = m[0], sl.phase = static_cast<int>(m[1]), sl.length = static_cast<int>(m[2]);
  auto a = acc.accessor<double, 1>();
  sl.eps = a[0], sl.ret = a[1];
  const Map map = map_of(sl);
  sl.map_name = map.name;
  sl.env->restoreState(map, std::vector<double>(env.data_ptr<double>(), env.data_ptr<double>() + env.numel()));
  sl.stack.restore(std::vector<float>(st.data_ptr<float>(), st.data_ptr<float>() + st.numel()));
}

/// The training settings a model file records: all but the session controls (time limits),
/// which do not change the network, so an interrupted and resumed run saves the same bytes.
std::map<std::string, std::string> modelSettings(const TrainSettings& s) {
  auto m = settingsAsText(s);
  m.erase("max-minutes");
  m.erase("checkpoint-minutes");
  return m;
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

TrainSummary Trainer::run() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (!fs::is_directory(out_)) throw std::runtime_error(out_.string() + ": cannot create the output folder");
  const fs::path ckpt = out_ / "checkpoint.pt", csv_path = out_ / "training.csv",
                 val_path = out_ / "validation.csv", diag_path = out_ / "diagnostics.csv";
  if (!resume_ && fs::exists(ckpt))
    throw std::invalid_argument(out_.string() + " already holds a training run; pass --resume or another --out");

  torch::manual_seed(static_cast<uint64_t>(s_.seed));
  const AgentDesign d = designFor(s_);
  EnvSettings es;
  es.collision_backend = s_.backend;
  es.max_decisions = static_cast<int>(s_.max_decisions);
  es.reward.follower_safety = d.follower_safety;
  es.reward.formation_cap_m = s_.formation_cap;
  es.guidance = {parseGuidance(s_.guidance), s_.guidance_lookahead, s_.guidance_margin};
  AgentSettings as{s_.gamma, s_.lr, s_.grad_clip, s_.tau, s_.double_dqn};
  DqnAgent agent(d.net, as);
  QNetwork actor(d.net), helper(d.net);  // the online network as of the last learning step
  copyWeights(agent.online(), actor);
  GreedyNetwork actor_fast(actor);  // the actor's forward pass, packed from `actor` while the learner works
  bool actor_stale = false;
  std::unique_ptr<ReplayBuffer> replay;
  if (d.prioritized) replay = std::make_unique<PrioritizedReplay>(s_.buffer, d.net.inputs, s_.per_alpha, s_.per_eps, s_.per_td_clip);
  else replay = std::make_unique<UniformReplay>(s_.buffer, d.net.inputs);
  const uint64_t base = static_cast<uint64_t>(s_.seed);
  std::mt19937_64 sample_rng(splitmix64(base * 4 + 1)), action_rng(splitmix64(base * 4 + 2)),
      curriculum_rng(splitmix64(base * 4 + 3));
  CurriculumSettings cs;
  cs.phase1_end = s_.phase1_end, cs.phase2_end = s_.phase2_end, cs.phase1_pair_collision_m = s_.phase1_pair_collision;
  cs.family = curriculumFamily(s_.layouts);
  const Map fixed_map = s_.curriculum ? Map{} : resolveTrainingMap(s_.maps);

  int64_t completed = 0, vector_steps = 0, updates = 0, transitions = 0;
  TrainSummary sum;
  double prior_wall = 0.0;
  std::deque<uint8_t> recent;
  int64_t csv_bytes = 0, val_bytes = 0;
  bool diag_resumed = false;  // the checkpoint holds diagnostics to continue
  LearnerDiagnostics diag;
  bool resumed_slots = false;  // the checkpoint holds the episodes in flight of this very run
  int64_t resumed_started = 0;

  torch::serialize::InputArchive saved;  // the checkpoint, read once; its slots are restored below
  if (resume_ && fs::exists(ckpt)) {
    saved.load_from(ckpt.string());
    torch::serialize::InputArchive a_online, a_target, a_opt;
    saved.read("online", a_online);
    saved.read("target", a_target);
    saved.read("optimizer", a_opt);
    agent.online()->load(a_online);
    agent.target()->load(a_target);
    agent.optimizer().load(a_opt);
    replay->load(saved);
    torch::Tensor c, sc, rc;
    saved.read("counters", c);
    saved.read("scores", sc);
    saved.read("recent", rc);
    auto ca = c.accessor<int64_t, 1>();
    completed = ca[0], vector_steps = ca[1], updates = ca[2], transitions = ca[3];
    csv_bytes = ca[4], val_bytes = ca[5], sum.best_episode = ca[6];
    auto sa = sc.accessor<double, 1>();
    sum.best_score = sa[0], sum.last_score = sa[1], prior_wall = sa[2];
    for (int64_t i = 0; i < rc.numel(); ++i) recent.push_back(rc.data_ptr<uint8_t>()[i]);
    readRng(saved, "rng_sample", sample_rng);
    readRng(saved, "rng_action", action_rng);
    readRng(saved, "rng_curriculum", curriculum_rng);
    copyWeights(agent.online(), actor);
    actor_fast.load(actor);
    torch::Tensor shape, st;
    resumed_slots = saved.try_read("shape", shape) && shape[0].item<int64_t>() == s_.envs &&
                    shape[1].item<int64_t>() == s_.episodes;
    resumed_started = saved.try_read("started", st) ? st.item<int64_t>() : completed;
    if (!resumed_slots)
      std::cerr << "train_leader: --envs or --episodes differs from the checkpoint's run; new episodes start from index "
                << resumed_started << " (a continuation, not an exact replay)\n";
    fs::resize_file(csv_path, csv_bytes, ec);
    fs::resize_file(val_path, val_bytes, ec);
    torch::Tensor db, ds;
    if (saved.try_read("diagnostics_bytes", db) && saved.try_read("diagnostics", ds) && fs::exists(diag_path)) {
      diag.restore(std::vector<double>(ds.data_ptr<double>(), ds.data_ptr<double>() + ds.numel()));
      fs::resize_file(diag_path, db.item<int64_t>(), ec);
      diag_resumed = true;
    }
    std::cerr << "train_leader: resuming " << out_.string() << " from its checkpoint at episode " << completed
              << " (" << replay->size() << " transitions in replay, " << updates << " updates)\n";
  } else if (resume_) {
    std::cerr << "train_leader: no checkpoint in " << out_.string() << "; starting a new run\n";
  }
  const bool append = resume_ && completed > 0;
  std::ofstream csv(csv_path, append ? std::ios::app : std::ios::trunc);
  std::ofstream val(val_path, append ? std::ios::app : std::ios::trunc);
  const bool diag_append = append && diag_resumed;  // a checkpoint from before diagnostics starts the file anew
  std::ofstream diag_csv(diag_path, diag_append ? std::ios::app : std::ios::trunc);
  if (!csv || !val || !diag_csv) throw std::runtime_error(out_.string() + ": cannot write the training logs");
  if (!append) {
    csv << "episode,start_index,phase,epsilon,outcome,return,length,map\n";
    val << "episode,hard_success,generalization_success,score,best\n";
  }
  if (!diag_append) diag_csv << LearnerDiagnostics::kHeader << "\n";
  writeSettings(out_ / "settings.yaml", s_, append);

  const int n = static_cast<int>(s_.envs);
  const int64_t in_dim = d.net.inputs;
  int64_t started = completed;
  std::vector<Slot> slots(n);
  auto startEpisode = [&](Slot& sl) {
    sl.index = started++;
    Map map;
    double d_coll = 0.5;
    sl.curriculum_rng = rngText(curriculum_rng);
    if (s_.curriculum) {
      EpisodeConfig cfg = curriculumEpisode(cs, sl.index, s_.episodes, curriculum_rng);
      sl.phase = cfg.phase;
      d_coll = cfg.d_collision_m;
      map = std::move(cfg.map);
    } else {
      sl.phase = 0;
      map = fixed_map;
    }
    sl.env->setPairCollisionDistance(d_coll);
    sl.map_name = map.name;
    sl.stack.reset(sl.env->reset(map, splitmix64(base * 0x10001ull + static_cast<uint64_t>(sl.index))));
    sl.eps = epsilonForEpisode(s_, sl.index);
    sl.ret = 0.0;
    sl.length = 0;
  };
  auto mapOf = [&](Slot& sl) {
    if (!s_.curriculum) return fixed_map;
    std::mt19937_64 r;
    std::istringstream(sl.curriculum_rng) >> r;
    EpisodeConfig cfg = curriculumEpisode(cs, sl.index, s_.episodes, r);
    sl.env->setPairCollisionDistance(cfg.d_collision_m);
    return cfg.map;
  };
  for (auto& sl : slots) {
    sl.env = std::make_unique<FormationEnv>(es);
    sl.stack = FrameStack(d.stack);
  }
  if (resume_) started = std::max(started, resumed_started);
  if (resumed_slots) {
    for (int i = 0; i < n; ++i) {
      readSlot(saved, i, slots[i], mapOf);
      if (slots[i].env->outcome() != Outcome::kRunning) startEpisode(slots[i]);  // ended with the run
    }
  } else {
    for (auto& sl : slots) startEpisode(sl);
  }

  const ModelInfo info{d.net, kObservationSize, d.stack, d.actions, parseAblations(s_.ablation), modelSettings(s_), "",
                       es.guidance};
  double last_ckpt = 0.0;
  auto validateNow = [&]() {
    const int ve = static_cast<int>(s_.validation_episodes);
    const Map hard = buildRoom(fixedRoom("hard"));
    copyWeights(actor, helper);
    OutcomeCounts hard_out{}, gen_out{};
    Worker side;
    side.post([&] {
      hard_out = greedyOutcomes(helper, d.stack, d.actions, es, [&](int) { return hard; },
                                [](int i) { return validationSeed(i); }, ve);
    });
    gen_out = greedyOutcomes(actor, d.stack, d.actions, es,
                             [&](int i) {
                               const uint64_t seed = validationSeed(100000 + i);
                               return validationMap(cs.family, seed);
                             },
                             [](int i) { return validationSeed(200000 + i); }, ve);
    side.wait();
    const int hard_ok = hard_out[static_cast<size_t>(Outcome::kSuccess)], gen_ok = gen_out[static_cast<size_t>(Outcome::kSuccess)];
    const double hr = double(hard_ok) / ve, gr = double(gen_ok) / ve, score = 0.5 * (hr + gr);
    sum.last_score = score;
    const bool best = score > sum.best_score;
    if (best) {
      sum.best_score = score;
      sum.best_episode = completed;
      saveModel(out_ / "model_best.pt", actor, info);
      last_ckpt = -1e18;  // checkpoint now, so a resumed run knows this best score
    }
    val << completed << "," << hr << "," << gr << "," << score << "," << (best ? 1 : 0) << "\n";
    val.flush();
    diag_csv << diag.closeInterval(completed, updates, slots[0].phase, epsilonForEpisode(s_, started),
                                   perBeta(s_, double(completed) / double(s_.episodes)),
                                   static_cast<int64_t>(replay->size()), hard_out, gen_out)
             << "\n";
    diag_csv.flush();
    std::cerr << "\ntrain_leader: validation at episode " << completed << ": hard " << 100 * hr << "%, " << familyValidationName(cs.family) << " "
              << 100 * gr << "%" << (best ? " (best so far, saved model_best.pt)" : "") << "\n";
  };

  auto checkpoint = [&]() {
    csv.flush();
    val.flush();
    diag_csv.flush();
    torch::serialize::OutputArchive ar, a_online, a_target, a_opt;
    agent.online()->save(a_online);
    agent.target()->save(a_target);
    agent.optimizer().save(a_opt);
    ar.write("online", a_online);
    ar.write("target", a_target);
    ar.write("optimizer", a_opt);
    replay->save(ar);
    ar.write("counters", torch::tensor({completed, vector_steps, updates, transitions,
                                        static_cast<int64_t>(fs::file_size(csv_path)),
                                        static_cast<int64_t>(fs::file_size(val_path)), sum.best_episode},
                                       torch::kInt64));
    ar.write("scores", torch::tensor({sum.best_score, sum.last_score, prior_wall + seconds()}, torch::kFloat64));
    std::vector<uint8_t> r(recent.begin(), recent.end());
    ar.write("recent", torch::from_blob(r.data(), {static_cast<int64_t>(r.size())}, torch::kUInt8).clone());
    ar.write("rng_sample", rngTensor(sample_rng));
    ar.write("rng_action", rngTensor(action_rng));
    ar.write("rng_curriculum", rngTensor(curriculum_rng));
    ar.write("started", torch::tensor({started}, torch::kInt64));
    ar.write("diagnostics_bytes", torch::tensor({static_cast<int64_t>(fs::file_size(diag_path))}, torch::kInt64));
    const std::vector<double> ds = diag.state();
    ar.write("diagnostics", torch::tensor(ds, torch::kFloat64));
    ar.write("shape", torch::tensor({int64_t{n}, s_.episodes}, torch::kInt64));
    for (int i = 0; i < n; ++i) writeSlot(ar, i, slots[i]);
    const fs::path tmp = ckpt.string() + ".tmp";
    ar.save_to(tmp.string());
    fs::rename(tmp, ckpt);
  };

  Worker learner;
  std::vector<float> obs_batch(n * in_dim);
  std::vector<float> t_obs(n * in_dim), t_next(n * in_dim), t_rew(n);
  std::vector<int> t_act(n);
  std::vector<uint8_t> t_term(n);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> any_action(0, d.actions.size() - 1);
  const bool tty = isatty(STDERR_FILENO);
  double last_progress = -100.0;
  const int64_t start_updates = updates, start_completed = completed;
  double last_loss = 0.0, last_q = 0.0;

  while (completed < s_.episodes) {
    if (g_stop || (s_.max_minutes > 0 && seconds() >= 60.0 * s_.max_minutes)) break;
    const bool learn = replay->size() >= s_.learning_starts && s_.updates_per_step > 0;
    const double beta = perBeta(s_, double(completed) / double(s_.episodes));
    if (learn) {
      learner.post([&] {
        for (int64_t k = 0; k < s_.updates_per_step; ++k) {
          ReplayBatch b = replay->sample(static_cast<int>(s_.batch), sample_rng, beta);
          UpdateStats st = agent.update(b);
          replay->updatePriorities(b.indices, st.td_abs);
          diag.add(st);
          last_loss = st.loss;
          last_q = st.mean_q;
        }
      });
    }
    // Actor: one step of every environment with epsilon-greedy actions of the actor's copy.
    if (actor_stale) actor_fast.load(actor);
    actor_stale = false;
    for (int i = 0; i < n; ++i)
      std::copy(slots[i].stack.values().begin(), slots[i].stack.values().end(), obs_batch.begin() + i * in_dim);
    const std::vector<int> greedy = actor_fast.greedy(obs_batch.data(), n);
    std::vector<std::pair<int, Outcome>> ended;
    for (int i = 0; i < n; ++i) {
      Slot& sl = slots[i];
      const int a = u01(action_rng) < sl.eps ? any_action(action_rng) : greedy[i];
      std::copy(sl.stack.values().begin(), sl.stack.values().end(), t_obs.begin() + i * in_dim);
      const StepResult r = sl.env->step(d.actions.actions[a]);
      sl.stack.push(r.observation);
      std::copy(sl.stack.values().begin(), sl.stack.values().end(), t_next.begin() + i * in_dim);
      t_act[i] = a;
      t_rew[i] = static_cast<float>(r.reward);
      t_term[i] = storedAsTerminal(r);
      sl.ret += r.reward;
      ++sl.length;
      if (r.terminated || r.truncated) ended.push_back({i, r.outcome});
    }
    if (learn) learner.wait();
    for (int i = 0; i < n; ++i) replay->add(&t_obs[i * in_dim], t_act[i], t_rew[i], &t_next[i * in_dim], t_term[i]);
    transitions += n;
    ++vector_steps;
    if (learn) {
      updates += s_.updates_per_step;
      copyWeights(agent.online(), actor);
      actor_stale = true;
    }
    bool validate_due = false;
    for (auto [i, outcome] : ended) {
      Slot& sl = slots[i];
      ++completed;
      csv << completed << "," << sl.index << "," << sl.phase << "," << sl.eps << "," << outcomeName(outcome) << ","
          << sl.ret << "," << sl.length << "," << sl.map_name << "\n";
      recent.push_back(outcome == Outcome::kSuccess);
      if (recent.size() > 500) recent.pop_front();
      if (s_.validate_every > 0 && completed % s_.validate_every == 0) validate_due = true;
      if (completed < s_.episodes) startEpisode(sl);
    }
    if (validate_due) validateNow();

    const double now = seconds();
    if (now - last_progress >= (tty ? 1.0 : 30.0)) {
      last_progress = now;
      const double succ = recent.empty() ? 0.0 : 100.0 * std::count(recent.begin(), recent.end(), 1) / recent.size();
      const double eps_now = epsilonForEpisode(s_, started);
      const double rate = now > 0 ? (completed - start_completed) / now : 0.0;
      const double eta = rate > 0 ? (s_.episodes - completed) / rate : 0.0;
      std::ostringstream line;
      line << "train_leader: ep " << completed << "/" << s_.episodes << " phase " << slots[0].phase << " eps "
           << std::fixed << std::setprecision(3) << eps_now << " success " << std::setprecision(1) << succ
           << "% (last " << recent.size() << ") " << std::setprecision(0) << (updates - start_updates) / std::max(now, 1e-9)
           << " upd/s loss " << std::setprecision(3) << last_loss << " Q " << std::setprecision(1) << last_q
           << " ETA " << fmtDuration(eta);
      std::cerr << (tty ? "\r" : "") << line.str() << (tty ? "   " : "\n") << std::flush;
    }
    if (now - last_ckpt >= 60.0 * s_.checkpoint_minutes) {
      checkpoint();
      last_ckpt = now;
    }
  }

  sum.episodes_done = completed;
  sum.finished = completed >= s_.episodes;
  // The last network is validated once when the run ends; resuming a finished run changes nothing
  // and validates nothing again.
  const bool ended_now = start_completed < s_.episodes;
  if (sum.finished && ended_now && (s_.validate_every == 0 || completed % s_.validate_every != 0)) validateNow();
  saveModel(out_ / "model_last.pt", agent.online(), info);
  if (sum.best_score < 0) saveModel(out_ / "model_best.pt", agent.online(), info);
  checkpoint();
  sum.wall_s = prior_wall + seconds();
  std::cerr << "\ntrain_leader: " << (sum.finished ? "finished" : "stopped") << " at episode " << completed << " after "
            << fmtDuration(sum.wall_s) << " of training; checkpoint and model_last.pt written to " << out_.string() << "\n";
  return sum;
}

}  // namespace fb
