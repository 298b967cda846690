#include "shield/stall_recovery.hpp"

#include <algorithm>
#include <cmath>

namespace fb {

bool StallRecovery::reset(const Map& map, const Pose2& leader, bool track) {
  s_now_ = mark_ = target_ = 0.0;
  since_ = left_ = 0;
  guide_ = PathGuide();
  if (!(s_.on || track) || !guide_.buildFrom(map, {leader.x, leader.y}, s_.margin_m)) return false;
  s_now_ = mark_ = guide_.project({leader.x, leader.y}, 0.0, 1.0);
  return true;
}

void StallRecovery::observe(const Pose2& leader) {
  if (!guide_.active()) return;
  // The leader moves under 0.1 m a decision: a window around the last progress keeps a leg of
  // the path beyond a wall from being taken for the one the leader is on.
  s_now_ = progressAt(leader, 1.0);
  if (!s_.on) return;
  if (left_ > 0) {
    if (--left_ == 0 || s_now_ >= target_) left_ = 0, mark_ = s_now_, since_ = 0;
    return;
  }
  if (s_now_ >= mark_ + s_.stall_m) {
    mark_ = s_now_, since_ = 0;
    return;
  }
  if (++since_ >= s_.after) left_ = s_.drive, target_ = s_now_ + s_.gain_m;
}

double StallRecovery::progressAt(const Pose2& leader, double reach_m) const {
  return guide_.project({leader.x, leader.y}, s_now_ - 0.5, s_now_ + reach_m);
}

Command StallRecovery::command(const Pose2& leader) const {
  const Vec2 p{leader.x, leader.y};
  const Vec2 to = guide_.at(s_now_ + s_.lookahead_m) - p;
  const double err = std::remainder(std::atan2(to.y(), to.x()) - leader.theta, 2.0 * M_PI);
  Command c;
  if (s_.reverse && std::abs(err) > 2 * M_PI / 3) {  // the target behind: back toward it
    const double back = std::remainder(err - M_PI, 2.0 * M_PI);
    c.w = std::clamp(s_.k_w * back, -1.0, 1.0);
    c.v = -s_.speed_mps * std::cos(back);
    return c;
  }
  c.w = std::clamp(s_.k_w * err, -1.0, 1.0);
  c.v = std::abs(err) < M_PI / 3 ? s_.speed_mps * std::cos(err) : 0.0;  // turn first when far off
  return c;
}

}  // namespace fb
