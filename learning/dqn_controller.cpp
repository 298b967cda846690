#include "learning/dqn_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace fb {

void limitReach(Observation& o, double reach) {
  const double e = std::hypot(o[0], o[1]);
  if (e > reach) {
    const double k = reach / e;
    o[0] = static_cast<float>(o[0] * k), o[1] = static_cast<float>(o[1] * k);
  }
  o[2] = static_cast<float>(std::min<double>(o[2], reach));
}

DqnController::DqnController(const std::filesystem::path& path, ShieldSettings shield, double reach_m)
    : DqnController(loadModel(path), shield, reach_m) {}

DqnController::DqnController(const LoadedModel& m, ShieldSettings shield, double reach_m)
    : info_(m.info), reach_m_(reach_m), net_(m.info.arch), stack_(m.info.stack, m.info.observation_size), shield_(shield),
      sim_stack_(stack_), recovery_(shield.recovery) {
  if (!(std::isfinite(reach_m) && reach_m >= 0)) throw std::invalid_argument("dqn: reach must be finite and non-negative");
  reach_ = reach_m / EnvSettings{}.position_scale_m;
  if (shield_.on && (shield_.horizon < 1 || shield_.candidates < 1 || shield_.hold < 1))
    throw std::invalid_argument("dqn: the shield's horizon, candidates and hold must be at least 1");
  if (shield_.recovery.on && (shield_.recovery.after < 1 || shield_.recovery.drive < 1))
    throw std::invalid_argument("dqn: the recovery's recover_after and recover_for must be at least 1");
  if (!(std::isfinite(shield_.wait_m) && shield_.wait_m >= 0 && std::isfinite(shield_.margin_m) && shield_.margin_m >= 0 &&
        std::isfinite(shield_.wait_speed_mps) && shield_.wait_speed_mps >= 0 && std::isfinite(shield_.margin_lag_m) &&
        shield_.margin_lag_m >= 0 && std::isfinite(shield_.berth_q) && shield_.berth_q >= 0 && std::isfinite(shield_.berth_m) &&
        shield_.berth_m >= 0 && std::isfinite(shield_.hurry) && shield_.hurry >= 0))
    throw std::invalid_argument(
        "dqn: the shield's wait, wait_speed, margin, margin_lag, berth_q, berth and hurry must be finite and non-negative");
  if (shield_.pace && shield_.wait_m <= 0) throw std::invalid_argument("dqn: the shield's pace needs a wait");
  QNetwork src = m.net;
  copyWeights(src, net_);
  net_->eval();
  fast_.load(net_);
  q_.resize(static_cast<size_t>(fast_.actions()));
}

void DqnController::reset(const Map&, const Pose2&, uint64_t) {
  fresh_ = true;
  stats_ = {};
  mirror_.reset();  // no world to copy: no shield
}

void DqnController::resetInWorld(const FormationEnv& env, uint64_t seed) {
  reset(env.map(), env.leader(), seed);
  reach_ = reach_m_ / env.settings().position_scale_m;  // the units this world observes in
  if (!shield_.on) return;
  mirror_ = env.copy();
  sim_ = env.copy();  // the world's settings, delay included; each prediction restores its state
  recovery_.reset(env.map(), env.leader(), shield_.margin_lag_m > 0);
}

const Observation& DqnController::seen(const Observation& features) {
  if (reach_ <= 0.0) return features;
  seen_ = features;
  limitReach(seen_, reach_);
  return seen_;
}

ControlOutput DqnController::command(const LeaderView& view) {
  if (fresh_) {
    stack_.reset(seen(view.features));
    fresh_ = false;
  } else {
    stack_.push(seen(view.features));
  }
  const bool shielding = mirror_ && mirror_->outcome() == Outcome::kRunning;
  const Command proposal = info_.actions.actions[fast_.greedy(stack_.values().data())];
  if (!shielding) return {proposal, ControlStatus::kOk};
  const Command c = paced(shieldedCommand(), *mirror_);
  ++stats_.shielded;
  stats_.interventions += c.v != proposal.v || c.w != proposal.w;
  mirror_->step(c);
  recovery_.observe(mirror_->leader());
  return {c, ControlStatus::kOk};
}

template <class NextCommand>
DqnController::Lasting DqnController::predict(const std::vector<double>& from, NextCommand next) {
  sim_->restoreState(mirror_->map(), from);
  sim_stack_ = stack_;
  const int lasting = shield_.horizon + 1;
  int clear = lasting;  // the first decision that ends below the margin
  double follower_clear = sim_->followerClearance(), leader_clear = sim_->leaderClearance();
  for (int d = 0; d < shield_.horizon; ++d) {
    const StepResult r = sim_->step(paced(next(d), *sim_));
    if (r.outcome == Outcome::kSuccess || r.truncated) return {lasting, clear, recovery_.pathLength(), follower_clear, leader_clear};
    if (r.terminated) return {d, std::min(clear, d)};
    follower_clear = std::min(follower_clear, sim_->followerClearance());
    leader_clear = std::min(leader_clear, sim_->leaderClearance());
    if (clear == lasting && std::min(sim_->leaderClearance(), sim_->followerClearance()) < shield_.margin_m) clear = d;
    sim_stack_.push(seen(r.observation));
  }
  // The leader moves under 0.1 m a decision: the window reaches as far as the horizon can.
  const double reach = 0.1 * shield_.horizon + 0.5;
  const double progress = recovery_.tracking() ? recovery_.progressAt(sim_->leader(), reach) : 0.0;
  return {lasting, clear, progress, follower_clear, leader_clear};
}

Command DqnController::shieldedCommand() {
  const std::vector<double> from = mirror_->saveState();
  if (recovery_.recovering()) {
    StallRecovery r = recovery_;  // the tracker, then the network once the recovery would end
    const Lasting l = predict(from, [&](int d) {
      if (d > 0) r.observe(sim_->leader());
      return r.recovering() ? r.command(sim_->leader()) : info_.actions.actions[fast_.greedy(sim_stack_.values().data())];
    });
    if (l.safe > shield_.horizon) return recovery_.command(mirror_->leader());
  }
  return info_.actions.actions[shielded(from)];
}

int DqnController::shielded(const std::vector<double>& from) {
  fast_.qValues(stack_.values().data(), 1, q_.data());
  std::vector<int> order(q_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return q_[a] > q_[b]; });  // greedy's first maximum first
  if (const double slow = slowSpeed(*mirror_); slow > 0 && !shield_.pace)  // wait for the follower: slow actions first
    std::stable_partition(order.begin(), order.end(), [&](int a) { return info_.actions.actions[a].v <= slow; });
  const int tried = std::min<int>(shield_.candidates, static_cast<int>(order.size()));
  std::vector<std::optional<Lasting>> seen(static_cast<size_t>(tried));  // predictions are deterministic
  const auto at = [&](int k) -> const Lasting& {
    if (!seen[k]) seen[k] = lasts(order[k], from);
    return *seen[k];
  };
  if (const int widest = widestBerth(order, tried, at); widest >= 0) return widest;
  int longest = order[0], longest_len = -1, first_safe = -1;
  Lasting first{0, 0};
  for (int k = 0; k < tried; ++k) {
    const Lasting& l = at(k);
    if (l.clear > shield_.horizon && preferred(l, first_safe >= 0 ? &first : nullptr))
      return order[k];  // safe and clear: the best-Q such action
    if (l.safe > shield_.horizon) {
      if (first_safe < 0) first_safe = order[k], first = l;
      continue;
    }
    if (l.safe > longest_len) longest = order[k], longest_len = l.safe;
  }
  return first_safe >= 0 ? first_safe : longest;
}

int DqnController::widestBerth(const std::vector<int>& order, int tried,
                               const std::function<const Lasting&(int)>& at) {
  if (shield_.berth_q <= 0 || hurrying(*mirror_)) return -1;
  int best = -1;
  double widest = -1.0;
  Lasting first{0, 0};
  bool have_first = false;
  for (int k = 0; k < tried && q_[order[k]] >= q_[order[0]] - shield_.berth_q; ++k) {
    const Lasting& l = at(k);
    if (l.safe <= shield_.horizon) continue;
    if (!have_first) first = l, have_first = true;
    if (l.clear <= shield_.horizon || !preferred(l, &first)) continue;
    const double clear = shield_.berth_pair ? std::min(l.follower_clear, l.leader_clear) : l.follower_clear;
    const double berth = std::min(clear, shield_.berth_m);
    if (berth > widest) best = order[k], widest = berth;
    if (widest >= shield_.berth_m) break;  // no later candidate is wider, and ties go to the higher Q
  }
  return best;
}

bool DqnController::preferred(const Lasting& l, const Lasting* first) const {
  return shield_.margin_lag_m <= 0 || !recovery_.tracking() || !first || l.progress >= first->progress - shield_.margin_lag_m;
}

bool DqnController::hurrying(const FormationEnv& env) const {
  return shield_.hurry > 0 && env.decision() >= shield_.hurry * env.settings().max_decisions;
}

double DqnController::slowSpeed(const FormationEnv& env) const {
  const FollowerSettings& f = env.settings().follower;
  if (shield_.wait_m <= 0 || hurrying(env) || env.pairDistance() <= f.d_des_m + shield_.wait_m) return 0.0;
  return shield_.wait_speed_mps > 0 ? shield_.wait_speed_mps : f.v_max_mps;
}

Command DqnController::paced(const Command& c, const FormationEnv& env) const {
  if (!shield_.pace) return c;
  const double slow = slowSpeed(env);
  if (slow <= 0 || std::abs(c.v) <= slow) return c;
  const double k = slow / std::abs(c.v);  // the same curvature w / v, at the slower speed
  return {c.v * k, c.w * k};
}

DqnController::Lasting DqnController::lasts(int action, const std::vector<double>& from) {
  return predict(from, [&](int d) {
    return info_.actions.actions[d < shield_.hold ? action : fast_.greedy(sim_stack_.values().data())];
  });
}

}  // namespace fb
