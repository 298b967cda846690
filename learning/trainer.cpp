// train_leader's settings (flags, validation, the saved text), what the ablations turn into, and
// the greedy episodes that validation and the tests run. The run itself: training_run.cpp.
#include "learning/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "learning/frame_stack.hpp"
#include "learning/gemm.hpp"
#include "learning/greedy_network.hpp"
#include "world/conditions.hpp"
#include "world/data_dir.hpp"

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

namespace {

/// The presets' names joined by "or", each with the flags it sets when `with_settings`.
std::string presetList(bool with_settings) {
  std::string out;
  for (const auto& p : trainingPresets()) {
    out += (out.empty() ? "" : " or ") + p.name;
    if (!with_settings) continue;
    std::string flags;
    for (const auto& [name, value] : p.settings) flags.append(flags.empty() ? "--" : " --").append(name).append(" ").append(value);
    out.append(" (").append(flags.empty() ? "none" : flags).append(")");
  }
  return out;
}

}  // namespace

std::vector<SettingField> settingFields(TrainSettings& s) {
  static const std::string preset_doc = "learner settings beyond the paper's, under flags left unset: " + presetList(true);
  return {
      {"preset", preset_doc, &s.preset},
      {"episodes", "training episodes (paper: 40,000)", &s.episodes},
      {"envs", "parallel environments (paper: 12)", &s.envs},
      {"seed", "seed of network init, exploration, replay and starts", &s.seed},
      {"curriculum", "three-phase curriculum with domain randomisation", &s.curriculum},
      {"maps", "training map without --curriculum: easy|medium|hard|FILE", &s.maps},
      {"layouts", "curriculum room family: paper (or spec: right-wall door, as the paper), varied (top-wall doors, rotated and mirrored rooms; validation on varied maps) suite (phase 3 in scenario-suite rooms; validation on suite rooms) or clutter (the suite's, phase 3 alternating suite rooms and dense-clutter worlds; validation on clutter worlds)", &s.layouts},
      {"ablation", "comma-separated Table 2 switches: no-dueling, no-per, no-stacking, no-golden-ratio, no-follower-safety", &s.ablation},
      {"backend", "collision backend of the training world: bullet|fcl", &s.backend},
      {"guidance", "where the observation's waypoint points: gate (the next gate's midpoint, the paper's) or path (a point ahead on the map's reference path; progress along it); recorded in the model", &s.guidance},
      {"guidance-lookahead", "path guidance: how far ahead of the leader's progress the waypoint lies [m]", &s.guidance_lookahead},
      {"sensing", "what the leader observes: paper (its 36 features) or follower (adds the follower's clearance, 12 rays around the follower and 8 leader rays behind the LiDAR's fan); recorded in the model", &s.sensing},
      {"conditions", "condition set each training and validation episode draws its follower and noise from (domain randomisation): nominal|realistic|harsh (data/conditions/NAME.yaml) or a .yaml file", &s.conditions},
      {"followers", "followers of the leader in every training and validation episode, 1 to 4 (the observation shows the first); recorded in the model", &s.followers},
      {"formation", "their shape: chain (each follows the one ahead) or wedge (slots in the leader's frame, closing to a column in passages)", &s.formation},
      {"formation-weight", "what the formation term charges per metre of |d_pair - d_des| each decision (the paper's: 0.3); more makes a leader that outruns its follower pay for it", &s.formation_weight},
      {"formation-cap", "the formation term's cap on |d_pair - d_des| [m]; the paper's 1 m stops charging a leader that outruns its follower", &s.formation_cap},
      {"max-speed", "the leader's top linear speed [m/s]: faster actions of the table are lowered to it, recorded in the model (the paper's table: 0.5; the follower is capped at 0.45)", &s.max_speed},
      {"follower-buffer", "the follower-safety term fires while the follower's centre is closer than this to the map [m] (the paper's: 0.40, 0.25 m of clearance)", &s.follower_buffer},
      {"follower-penalty", "what the follower-safety term charges per decision inside the buffer (the paper's: 0.5)", &s.follower_penalty},
      {"leader-buffer", "a leader-safety term, not the paper's, fires while the leader's rim clearance is below this [m]", &s.leader_buffer},
      {"leader-penalty", "what the leader-safety term charges per decision inside its buffer (0: off, the paper's reward)", &s.leader_penalty},
      {"guidance-margin", "path guidance: clearance the path keeps beyond the leader's radius where it can (else 0.1) [m]", &s.guidance_margin},
      {"gamma", "discount factor", &s.gamma},
      {"lr", "Adam learning rate", &s.lr},
      {"lr-end", "learning rate at the end, reached linearly from --lr over the episodes; negative: --lr throughout (the paper's)", &s.lr_end},
      {"grad-clip", "gradient-norm clip", &s.grad_clip},
      {"n-step", "n-step returns: rewards summed per replayed transition, bootstrapping with gamma^n (the paper's: 1)", &s.n_step},
      {"huber-delta", "where the Huber loss turns from squared to linear in |TD| (the paper's Smooth L1: 1)", &s.huber_delta},
      {"tau", "Polyak rate of the target network", &s.tau},
      {"average-tau", "> 0: validate and save an exponential average of the online network's weights, at this rate per update, instead of the online network (weight averaging; 0: the paper's, none)", &s.average_tau},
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
      {"keep-validated", "also save every validated network as validated/episode-N.pt, for model-selection studies (under 1 MB each at the default widths)", &s.keep_validated},
      {"checkpoint-minutes", "checkpoint interval [min]", &s.checkpoint_minutes},
      {"max-minutes", "stop cleanly with a checkpoint after this long [min]; 0: no limit", &s.max_minutes},
      {"stop-after", "stop cleanly with a checkpoint at the first step with this many episodes done; 0: no such stop (tests stop runs at a defined point with it)", &s.stop_after},
      {"hold-at-stop", "at --stop-after, write the checkpoint, say 'holding' and wait for SIGINT or SIGTERM before stopping", &s.hold_at_stop},
      {"learner", "who computes each update: native (the hand-written update, the default) or torch (LibTorch's autograd and Adam, the path native replaced and is tested against; its updates about 2x slower, the 40k curriculum about 1.5x). The two give runs of equal quality, not the same bytes", &s.learner},
      {"gemm", "the library of the native update's matrix products: openblas (the default) or onednn (oneDNN's sgemm, which runs AVX-512 kernels where the CPU has them). They give runs of equal quality, not the same bytes", &s.gemm},
      {"update-threads", "threads of each gradient update: 1, 2, or 0 for 2 where the machine has two cores (the result is the same)", &s.update_threads},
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

const std::vector<TrainingPreset>& trainingPresets() {
  static const std::vector<TrainingPreset> presets{
      {"paper", {}},
      // a lower learning rate annealed to 0 and weight averaging (README, the stability study)
      {"stable", {{"lr", "1e-4"}, {"lr-end", "0"}, {"average-tau", "1e-4"}}},
  };
  return presets;
}

namespace {

const TrainingPreset* findPreset(const std::string& name) {
  for (const auto& p : trainingPresets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string unknownPreset(const std::string& name) {
  return "--preset must be " + presetList(false) + ", not '" + name + "'";
}

}  // namespace

void applyPreset(TrainSettings& s, const std::function<bool(const std::string&)>& given) {
  const TrainingPreset* p = findPreset(s.preset);
  if (!p) throw std::invalid_argument(unknownPreset(s.preset));
  for (const auto& setting : p->settings) {
    const std::string &name = setting.first, &value = setting.second;  // named: lambdas capture them (C++17)
    if (given(name)) continue;
    for (auto& f : settingFields(s))
      if (f.name == name)
        std::visit([&](auto* field) {
          using T = std::decay_t<decltype(*field)>;
          if constexpr (std::is_same_v<T, double>) *field = std::stod(value);
          else if constexpr (std::is_same_v<T, int64_t>) *field = std::stoll(value);
          else if constexpr (std::is_same_v<T, bool>) *field = value == "1" || value == "true";
          else *field = value;
        }, f.value);
  }
}

void validate(const TrainSettings& s) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  TrainSettings copy = s;
  for (auto& f : settingFields(copy))
    if (auto* d = std::get_if<double*>(&f.value)) need(std::isfinite(**d), "--" + f.name + " must be a finite number");
  need(findPreset(s.preset) != nullptr, unknownPreset(s.preset));
  need(s.episodes >= 1 && s.episodes <= kMaxEpisodes, "--episodes must be in [1, 100000000]");
  need(s.envs >= 1 && s.envs <= 256, "--envs must be in [1, 256]");
  need(s.seed >= 0 && static_cast<uint64_t>(s.seed) <= kMaxStreamSeed, "--seed must be in [0, 268435455]");
  need(s.gamma >= 0 && s.gamma <= 1, "--gamma must be in [0, 1]");
  need(s.lr > 0, "--lr must be positive");
  need(s.lr_end <= s.lr, "--lr-end must not exceed --lr (negative: constant --lr)");
  need(s.grad_clip > 0, "--grad-clip must be positive");
  need(s.huber_delta > 0, "--huber-delta must be positive");
  need(s.n_step >= 1 && s.n_step <= 20, "--n-step must be in [1, 20]");
  need(s.tau > 0 && s.tau <= 1, "--tau must be in (0, 1]");
  need(s.average_tau >= 0 && s.average_tau <= 1, "--average-tau must be in [0, 1]");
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
  need(s.validate_every >= 0, "--validate-every must be >= 0");
  need(s.validation_episodes >= 1 && s.validation_episodes <= kMaxValidationEpisodes,
       "--validation-episodes must be in [1, 1000000]");
  need(s.checkpoint_minutes > 0, "--checkpoint-minutes must be positive");
  need(s.max_minutes >= 0, "--max-minutes must be non-negative");
  need(s.stop_after >= 0 && s.stop_after <= kMaxEpisodes, "--stop-after must be in [0, 100000000]");
  need(!s.hold_at_stop || s.stop_after > 0, "--hold-at-stop needs --stop-after");
  need(s.learner == "native" || s.learner == "torch", "--learner must be native or torch");
  parseGemm(s.gemm);  // "--gemm must be openblas or onednn"
  need(s.gemm == "openblas" || s.learner == "native", "--gemm onednn needs --learner native (LibTorch's update makes its own products)");
  need(s.update_threads >= 0 && s.update_threads <= 2, "--update-threads must be 0, 1 or 2");
  need(s.max_decisions >= 1, "--max-decisions must be at least 1");
  CurriculumSettings c;
  c.phase1_end = s.phase1_end, c.phase2_end = s.phase2_end, c.phase1_pair_collision_m = s.phase1_pair_collision;
  validate(c);
  parseAblations(s.ablation);
  need(s.layouts == "spec" || s.layouts == "paper" || s.layouts == "varied" || s.layouts == "suite" ||
           s.layouts == "clutter",
       "--layouts must be paper (or spec), varied, suite or clutter");
  need(s.guidance == "gate" || s.guidance == "path", "--guidance must be gate or path");
  need(validGuidanceLookahead(s.guidance_lookahead), "--guidance-lookahead must be in (0, 10]");
  need(validGuidanceMargin(s.guidance_margin), "--guidance-margin must be in [0, 1]");
  need(s.sensing == "paper" || s.sensing == "follower", "--sensing must be paper or follower");
  try {
    loadConditions(s.conditions, findDataDir());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--conditions: ") + e.what());
  }
  need(s.followers >= 1 && s.followers <= kMaxFollowers, "--followers must be in [1, 4]");
  need(s.formation == "chain" || s.formation == "wedge", "--formation must be chain or wedge");
  need(s.formation_weight >= 0 && s.formation_weight <= 10, "--formation-weight must be in [0, 10]");
  need(s.formation_cap > 0 && s.formation_cap <= 20, "--formation-cap must be in (0, 20]");
  const double top = std::max(topSpeed(goldenRatioActions()), topSpeed(evenlySpacedActions()));
  std::ostringstream top_text;
  top_text << top;
  need(s.max_speed > 0 && s.max_speed <= top, "--max-speed must be in (0, " + top_text.str() + "] (the tables' top speed)");
  need(s.follower_buffer > 0 && s.follower_buffer <= 1, "--follower-buffer must be in (0, 1]");
  need(s.follower_penalty >= 0 && s.follower_penalty <= 10, "--follower-penalty must be in [0, 10]");
  need(s.leader_buffer > 0 && s.leader_buffer <= 1, "--leader-buffer must be in (0, 1]");
  need(s.leader_penalty >= 0 && s.leader_penalty <= 10, "--leader-penalty must be in [0, 10]");
  const auto names = collisionBackends();
  need(std::find(names.begin(), names.end(), s.backend) != names.end(), "--backend must be bullet or fcl");
}

AgentDesign designFor(const TrainSettings& s) {
  const auto ab = parseAblations(s.ablation);
  auto has = [&](const char* n) { return std::find(ab.begin(), ab.end(), n) != ab.end(); };
  AgentDesign d;
  d.stack = has("no-stacking") ? 1 : 3;
  d.prioritized = !has("no-per");
  d.actions = cappedSpeed(has("no-golden-ratio") ? evenlySpacedActions() : goldenRatioActions(), s.max_speed);
  d.follower_safety = !has("no-follower-safety");
  d.features = observationSize(parseSensing(s.sensing));
  d.net.inputs = int64_t{d.features} * d.stack;
  d.net.hidden = s.hidden;
  d.net.head = s.head;
  d.net.actions = d.actions.size();
  d.net.dueling = !has("no-dueling");
  return d;
}

EnvSettings envSettingsFor(const TrainSettings& s, const AgentDesign& d) {
  EnvSettings es;
  es.collision_backend = s.backend;
  es.max_decisions = static_cast<int>(s.max_decisions);
  es.reward.follower_safety = d.follower_safety;
  es.reward.follower_buffer_m = s.follower_buffer;
  es.reward.follower_safety_penalty = s.follower_penalty;
  es.reward.leader_buffer_m = s.leader_buffer;
  es.reward.leader_safety_penalty = s.leader_penalty;
  es.reward.formation_weight = s.formation_weight;
  es.reward.formation_cap_m = s.formation_cap;
  es.guidance = {parseGuidance(s.guidance), s.guidance_lookahead, s.guidance_margin};
  es.sensing = parseSensing(s.sensing);
  es.conditions = loadConditions(s.conditions, findDataDir());
  es.formation.followers = static_cast<int>(s.followers);
  es.formation.shape = parseFormation(s.formation);
  return es;
}

double epsilonForEpisode(const TrainSettings& s, int64_t episode) {
  return std::max(s.eps_min, s.eps_start * std::pow(s.eps_decay, static_cast<double>(episode)));
}

double perBeta(const TrainSettings& s, double fraction) {
  return s.per_beta_start + (s.per_beta_end - s.per_beta_start) * std::clamp(fraction, 0.0, 1.0);
}

double learningRate(const TrainSettings& s, double fraction) {
  if (s.lr_end < 0) return s.lr;
  return s.lr + (s.lr_end - s.lr) * std::clamp(fraction, 0.0, 1.0);
}

GreedyRecord greedyEpisodes(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& es, double gamma,
                            const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                            int episodes) {
  GreedyNetwork fast(net);  // the same decision path as the dqn controller of compare
  FormationEnv env(es);
  FrameStack fs(stack, observationSize(es.sensing));
  GreedyRecord rec;
  std::vector<float> q(static_cast<size_t>(fast.actions()));
  std::vector<double> rewards;
  for (int i = 0; i < episodes; ++i) {
    fs.reset(env.reset(map_for(i), seed_for(i)));
    rewards.clear();
    for (;;) {
      fast.qValues(fs.values().data(), 1, q.data());
      const auto best = std::max_element(q.begin(), q.end());  // the first maximum, as greedy()
      rec.q_sum += *best;
      const StepResult r = env.step(actions.actions[static_cast<size_t>(best - q.begin())]);
      rewards.push_back(r.reward);
      fs.push(r.observation);
      if (r.terminated || r.truncated) {
        ++rec.outcomes[static_cast<size_t>(r.outcome)];
        break;
      }
    }
    double g = 0.0;
    for (auto it = rewards.rbegin(); it != rewards.rend(); ++it) rec.return_sum += (g = *it + gamma * g);
    rec.decisions += static_cast<int64_t>(rewards.size());
  }
  return rec;
}

int greedySuccesses(QNetwork& net, int stack, const ActionTable& actions, const EnvSettings& es,
                    const std::function<Map(int)>& map_for, const std::function<uint64_t(int)>& seed_for,
                    int episodes) {
  return greedyEpisodes(net, stack, actions, es, 0.99, map_for, seed_for, episodes).outcomes[static_cast<size_t>(Outcome::kSuccess)];
}

}  // namespace fb
