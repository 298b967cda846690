#include "learning/dqn_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fb {

DqnController::DqnController(const std::filesystem::path& path, ShieldSettings shield)
    : DqnController(loadModel(path), shield) {}

DqnController::DqnController(const LoadedModel& m, ShieldSettings shield)
    : info_(m.info), net_(m.info.arch), stack_(m.info.stack, m.info.observation_size), shield_(shield),
      sim_stack_(stack_), recovery_(shield.recovery) {
  if (shield_.on && (shield_.horizon < 1 || shield_.candidates < 1 || shield_.hold < 1))
    throw std::invalid_argument("dqn: the shield's horizon, candidates and hold must be at least 1");
  if (shield_.recovery.on && (shield_.recovery.after < 1 || shield_.recovery.drive < 1))
    throw std::invalid_argument("dqn: the recovery's recover_after and recover_for must be at least 1");
  if (!(std::isfinite(shield_.wait_m) && shield_.wait_m >= 0 && std::isfinite(shield_.margin_m) && shield_.margin_m >= 0 &&
        std::isfinite(shield_.wait_speed_mps) && shield_.wait_speed_mps >= 0))
    throw std::invalid_argument("dqn: the shield's wait, wait_speed and margin must be finite and non-negative");
  QNetwork src = m.net;
  copyWeights(src, net_);
  net_->eval();
  fast_.load(net_);
  q_.resize(static_cast<size_t>(fast_.actions()));
}

void DqnController::reset(const Map&, const Pose2&, uint64_t) {
  fresh_ = true;
  mirror_.reset();  // no world to copy: no shield
}

void DqnController::resetInWorld(const FormationEnv& env, uint64_t seed) {
  reset(env.map(), env.leader(), seed);
  if (!shield_.on) return;
  mirror_ = env.copy();
  sim_ = env.copy();  // the world's settings, delay included; each prediction restores its state
  recovery_.reset(env.map(), env.leader());
}

ControlOutput DqnController::command(const LeaderView& view) {
  if (fresh_) {
    stack_.reset(view.features);
    fresh_ = false;
  } else {
    stack_.push(view.features);
  }
  const bool shielding = mirror_ && mirror_->outcome() == Outcome::kRunning;
  if (!shielding) return {info_.actions.actions[fast_.greedy(stack_.values().data())], ControlStatus::kOk};
  const Command c = shieldedCommand();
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
  for (int d = 0; d < shield_.horizon; ++d) {
    const StepResult r = sim_->step(next(d));
    if (r.outcome == Outcome::kSuccess || r.truncated) return {lasting, clear};
    if (r.terminated) return {d, std::min(clear, d)};
    if (clear == lasting && std::min(sim_->leaderClearance(), sim_->followerClearance()) < shield_.margin_m) clear = d;
    sim_stack_.push(r.observation);
  }
  return {lasting, clear};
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
  const FollowerSettings& f = mirror_->settings().follower;
  if (shield_.wait_m > 0 && mirror_->pairDistance() > f.d_des_m + shield_.wait_m) {  // wait for the follower
    const double slow = shield_.wait_speed_mps > 0 ? shield_.wait_speed_mps : f.v_max_mps;
    std::stable_partition(order.begin(), order.end(), [&](int a) { return info_.actions.actions[a].v <= slow; });
  }
  const int tried = std::min<int>(shield_.candidates, static_cast<int>(order.size()));
  int longest = order[0], longest_len = -1, first_safe = -1;
  for (int k = 0; k < tried; ++k) {
    const Lasting l = lasts(order[k], from);
    if (l.clear > shield_.horizon) return order[k];  // safe and clear: the best-Q such action
    if (l.safe > shield_.horizon) {
      if (first_safe < 0) first_safe = order[k];
      continue;
    }
    if (l.safe > longest_len) longest = order[k], longest_len = l.safe;
  }
  return first_safe >= 0 ? first_safe : longest;
}

DqnController::Lasting DqnController::lasts(int action, const std::vector<double>& from) {
  return predict(from, [&](int d) {
    return info_.actions.actions[d < shield_.hold ? action : fast_.greedy(sim_stack_.values().data())];
  });
}

}  // namespace fb
