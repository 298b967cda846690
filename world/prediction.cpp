#include "world/prediction.hpp"

#include <limits>

namespace fb {

DelayEstimator::DelayEstimator(const EnvSettings& model, int max_delay, int window, double rate)
    : nominal_(model.follower), dt_(model.physics_dt_s), substeps_(model.substeps), window_(window), rate_(rate),
      score_(static_cast<size_t>(max_delay) + 1, 0.0), estimate_(model.follower.delay_decisions) {}

void DelayEstimator::observe(const LeaderView& view) {
  seen_.push_back(view.follower);
  if (static_cast<int>(seen_.size()) > window_ + 1) seen_.pop_front();
  if (static_cast<int>(seen_.size()) <= window_ || !view.trail) return;
  const std::deque<Pose2>& t = *view.trail;
  const int steps = window_ * substeps_;
  for (size_t h = 0; h < score_.size(); ++h) {
    const int lag = static_cast<int>(h) * substeps_;
    if (steps + lag + 1 > static_cast<int>(t.size())) break;  // a trail too short for this delay
    FollowerSettings f = nominal_;
    f.delay_decisions = static_cast<int>(h);
    PdFollower pd(f);
    Pose2 F = seen_.front();
    for (int j = 0; j < steps; ++j) {  // physics step j after the window's start, its leader pose lag steps older
      const Pose2& leader_seen = t[t.size() - 1 - static_cast<size_t>(steps - j + lag)];
      const Command c = pd.command(F, leader_seen, dt_);
      F = integrateUnicycle(F, c.v, c.w, dt_);
    }
    const double miss = (F.position() - view.follower.position()).squaredNorm();
    score_[h] = observed_ == 0 ? miss : (1 - rate_) * score_[h] + rate_ * miss;
  }
  if (++observed_ < 5) return;
  // The least mean square, kept until another delay's is clearly smaller (a noisy sighting moves
  // every score; the estimate should not follow each one).
  size_t best = static_cast<size_t>(estimate_);
  for (size_t h = 0; h < score_.size(); ++h)
    if (score_[h] < score_[best]) best = h;
  if (score_[best] < (1.0 - kSwitch) * score_[static_cast<size_t>(estimate_)]) estimate_ = static_cast<int>(best);
}

}  // namespace fb
