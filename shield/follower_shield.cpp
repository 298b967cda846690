#include "shield/follower_shield.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "world/prediction.hpp"

namespace fb {

void validateShield(const ShieldSettings& s, const std::string& c) {
  if (s.on && (s.horizon < 1 || s.candidates < 1 || s.hold < 1))
    throw std::invalid_argument(c + ": the shield's horizon, candidates and hold must be at least 1");
  if (s.recovery.on && (s.recovery.after < 1 || s.recovery.drive < 1))
    throw std::invalid_argument(c + ": the recovery's recover_after and recover_for must be at least 1");
  for (double x : {s.wait_m, s.margin_m, s.wait_speed_mps, s.margin_lag_m, s.berth_m, s.hurry})
    if (!(std::isfinite(x) && x >= 0))
      throw std::invalid_argument(c + ": the shield's wait, wait_speed, rim_margin, margin_lag, berth and hurry must be "
                                      "finite and non-negative");
  if (s.berth_rank < 0) throw std::invalid_argument(c + ": the shield's berth_rank must be non-negative");
  if (s.pace && s.wait_m <= 0) throw std::invalid_argument(c + ": the shield's pace needs a wait");
}

ShieldedController::ShieldedController(std::unique_ptr<Controller> leader, ShieldSettings s, std::string name)
    : leader_(std::move(leader)), s_(s), table_(goldenRatioActions()), recovery_(s.recovery) {
  if (!leader_) throw std::invalid_argument(name + ": no leader to shield");
  validateShield(s_, name);
}

void ShieldedController::reset(const Map& map, const Pose2& leader_start, uint64_t seed) {
  leader_->reset(map, leader_start, seed);
  stats_ = {};
  world_.reset();  // no follower model: no shield
}

void ShieldedController::start(const EpisodeStart& st) {
  leader_->start(st);
  stats_ = {};
  world_.reset();
  estimator_.reset();
  if (!s_.on) return;
  if (s_.estimate) estimator_.emplace(st.model.settings());
  world_ = std::make_unique<PredictionWorld>(st.model, st.view);
  recovery_.reset(*st.view.map, st.view.pose, s_.margin_lag_m > 0);
}

ControllerStats ShieldedController::stats() const {
  ControllerStats st = leader_->stats();
  st.shielded = stats_.shielded;
  st.interventions = stats_.interventions;
  return st;
}

ControlOutput ShieldedController::command(const LeaderView& view) {
  const ControlOutput own = leader_->command(view);
  if (!world_) return own;
  if (view.decision > 0) recovery_.observe(view.pose);  // the pose the last decision reached
  if (estimator_) estimator_->observe(view);
  world_->restart(view, estimator_ ? estimator_->delay() : -1);
  now_ = paceOf(view);
  const Command c = paced(shieldedCommand(own.command, view.pose), now_);
  ++stats_.shielded;
  stats_.interventions += c.v != own.command.v || c.w != own.command.w;
  return {c, own.status};
}

template <class NextCommand>
ShieldedController::Lasting ShieldedController::predict(NextCommand next) {
  const std::unique_ptr<Controller> policy = leader_->clone();
  const int lasting = s_.horizon + 1;
  FormationEnv& sim = world_->sim();
  const PairPrediction p = predictPair(sim, world_->map(), world_->from(), s_.horizon, s_.margin_m,
                                       [&](int d) { return paced(next(d, policy.get(), sim), paceOf(sim)); });
  const int clear = p.below_margin < 0 ? lasting : p.below_margin;
  if (p.end.outcome == Outcome::kSuccess || p.end.truncated)
    return {lasting, clear, recovery_.pathLength(), p.follower_clear_m, p.leader_clear_m};
  if (p.end.terminated) return {p.decisions - 1, std::min(clear, p.decisions - 1)};
  // The leader moves under 0.1 m a decision: the window reaches as far as the horizon can.
  const double reach = 0.1 * s_.horizon + 0.5;
  const double progress = recovery_.tracking() ? recovery_.progressAt(sim.leader(), reach) : 0.0;
  return {lasting, clear, progress, p.follower_clear_m, p.leader_clear_m};
}

ShieldedController::Lasting ShieldedController::lasts(const Command& candidate) {
  return predict([&](int d, Controller* policy, FormationEnv& sim) {
    if (!policy) return candidate;
    if (d >= s_.hold) return policy->command(sim.view()).command;
    if (d > 0) policy->observe(sim.view());  // the copy sees every predicted decision
    return candidate;
  });
}

std::vector<Command> ShieldedController::candidates(const Command& proposal) const {
  std::vector<Command> order = leader_->alternatives();
  if (!order.empty()) return order;
  // A leader without alternatives: its command, then the table's actions nearest to it first.
  order = table_.actions;
  const auto gap = [&](const Command& a) { return std::hypot((a.v - proposal.v) / 0.5, a.w - proposal.w); };
  std::stable_sort(order.begin(), order.end(), [&](const Command& a, const Command& b) { return gap(a) < gap(b); });
  order.insert(order.begin(), proposal);
  return order;
}

Command ShieldedController::shieldedCommand(const Command& proposal, const Pose2& pose) {
  if (recovery_.recovering()) {
    StallRecovery r = recovery_;  // the tracker, then the leader once the recovery would end
    const Lasting l = predict([&](int d, Controller* policy, FormationEnv& sim) {
      if (d > 0) r.observe(sim.leader());
      if (policy && !r.recovering()) return policy->command(sim.view()).command;
      if (policy && d > 0) policy->observe(sim.view());
      return r.command(sim.leader());
    });
    if (l.safe > s_.horizon) return recovery_.command(pose);
  }
  return shielded(candidates(proposal));
}

Command ShieldedController::shielded(std::vector<Command> order) {
  if (const double slow = slowSpeed(now_); slow > 0 && !s_.pace)  // wait for the follower: slow ones first
    std::stable_partition(order.begin(), order.end(), [&](const Command& a) { return a.v <= slow; });
  const int tried = std::min<int>(s_.candidates, static_cast<int>(order.size()));
  std::vector<std::optional<Lasting>> seen(static_cast<size_t>(tried));  // predictions are deterministic
  const auto at = [&](int k) -> const Lasting& {
    if (!seen[k]) seen[k] = lasts(order[k]);
    return *seen[k];
  };
  if (const int widest = widestBerth(tried, at); widest >= 0) return order[widest];
  int longest = 0, longest_len = -1, first_safe = -1;
  Lasting first{0, 0};
  for (int k = 0; k < tried; ++k) {
    const Lasting& l = at(k);
    if (l.clear > s_.horizon && preferred(l, first_safe >= 0 ? &first : nullptr)) return order[k];
    if (l.safe > s_.horizon) {
      if (first_safe < 0) first_safe = k, first = l;
      continue;
    }
    if (l.safe > longest_len) longest = k, longest_len = l.safe;
  }
  return order[first_safe >= 0 ? first_safe : longest];
}

template <class At>
int ShieldedController::widestBerth(int tried, At at) {
  if (s_.berth_rank <= 0 || hurrying(now_)) return -1;
  int best = -1;
  double widest = -1.0;
  Lasting first{0, 0};
  bool have_first = false;
  for (int k = 0; k < std::min(tried, s_.berth_rank); ++k) {
    const Lasting& l = at(k);
    if (l.safe <= s_.horizon) continue;
    if (!have_first) first = l, have_first = true;
    if (l.clear <= s_.horizon || !preferred(l, &first)) continue;
    const double clear = s_.berth_pair ? std::min(l.follower_clear, l.leader_clear) : l.follower_clear;
    const double berth = std::min(clear, s_.berth_m);
    if (berth > widest) best = k, widest = berth;
    if (widest >= s_.berth_m) break;  // no later candidate is wider, and ties go to the earlier
  }
  return best;
}

bool ShieldedController::preferred(const Lasting& l, const Lasting* first) const {
  return s_.margin_lag_m <= 0 || !recovery_.tracking() || !first || l.progress >= first->progress - s_.margin_lag_m;
}

bool ShieldedController::hurrying(const Pace& p) const {
  return s_.hurry > 0 && p.decision >= s_.hurry * world_->sim().settings().max_decisions;
}

double ShieldedController::slowSpeed(const Pace& p) const {
  const FollowerSettings& f = world_->sim().settings().follower;  // the nominal follower
  if (s_.wait_m <= 0 || hurrying(p) || p.pair_m <= f.d_des_m + s_.wait_m) return 0.0;
  return s_.wait_speed_mps > 0 ? s_.wait_speed_mps : f.v_max_mps;
}

Command ShieldedController::paced(const Command& c, const Pace& p) const {
  if (!s_.pace) return c;
  const double slow = slowSpeed(p);
  if (slow <= 0 || std::abs(c.v) <= slow) return c;
  const double k = slow / std::abs(c.v);  // the same curvature w / v, at the slower speed
  return {c.v * k, c.w * k};
}

}  // namespace fb
