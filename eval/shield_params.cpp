#include "eval/shield_params.hpp"

#include <stdexcept>
#include <string>

namespace fb {
namespace {

/// Refuses a shield setting that would change nothing, so that a misspelt study does not
/// run silently as another: every shield setting needs shield=1, and a setting that modifies
/// another (wait_speed and pace the wait, berth and berth_pair the berth window, ...) needs it on.
void refuseIdleSettings(const ShieldSettings& s, const std::string& c) {
  const ShieldSettings d;
  struct Setting {
    const char* key;
    bool set;          ///< differs from its default
    bool modifies;     ///< what it modifies is on (true for the settings that modify nothing else)
    const char* needs; ///< what it modifies, as the error names it
  };
  const bool waits = s.wait_m > 0, window = s.berth_rank > 0, recovers = s.recovery.on;
  const Setting settings[] = {
      {"horizon", s.horizon != d.horizon, true, ""},
      {"candidates", s.candidates != d.candidates, true, ""},
      {"hold", s.hold != d.hold, true, ""},
      {"wait", s.wait_m != d.wait_m, true, ""},
      {"wait_speed", s.wait_speed_mps != d.wait_speed_mps, waits, "wait > 0"},
      {"pace", s.pace, waits, "wait > 0"},
      {"rim_margin", s.margin_m != d.margin_m, true, ""},
      {"margin_lag", s.margin_lag_m != d.margin_lag_m, s.margin_m > 0 || window, "rim_margin > 0 or berth_rank > 0"},
      {"berth_rank", s.berth_rank != d.berth_rank, true, ""},
      {"berth", s.berth_m != d.berth_m, window, "berth_rank > 0"},
      {"berth_pair", s.berth_pair, window, "berth_rank > 0"},
      {"hurry", s.hurry != d.hurry, waits || window, "wait > 0 or berth_rank > 0"},
      {"recover", recovers, true, ""},
      {"recover_after", s.recovery.after != d.recovery.after, recovers, "recover=1"},
      {"recover_for", s.recovery.drive != d.recovery.drive, recovers, "recover=1"},
      {"estimate", s.estimate, true, ""},
  };
  for (const Setting& x : settings) {
    const char* needs = !x.set ? nullptr : !s.on ? "shield=1" : !x.modifies ? x.needs : nullptr;
    if (needs) throw std::invalid_argument(c + ": parameter " + x.key + "= needs " + needs);
  }
}

}  // namespace

ShieldSettings shieldSettings(const Params& p, const std::string& c) {
  ShieldSettings s;
  s.on = paramBool(p, c, "shield");
  s.horizon = static_cast<int>(paramInt(p, c, "horizon", 1, 400));
  s.candidates = static_cast<int>(paramInt(p, c, "candidates", 1, 1024));
  s.hold = static_cast<int>(paramInt(p, c, "hold", 1, 400));
  s.wait_m = paramDouble(p, c, "wait", 0, 10);
  s.wait_speed_mps = paramDouble(p, c, "wait_speed", 0, 1);
  s.pace = paramBool(p, c, "pace");
  s.berth_m = paramDouble(p, c, "berth", 0, 1);
  s.berth_rank = static_cast<int>(paramInt(p, c, "berth_rank", 0, 1024));
  s.berth_pair = paramBool(p, c, "berth_pair");
  s.hurry = paramDouble(p, c, "hurry", 0, 1);
  s.margin_m = paramDouble(p, c, "rim_margin", 0, 1);
  s.margin_lag_m = paramDouble(p, c, "margin_lag", 0, 10);
  s.recovery.on = paramBool(p, c, "recover");
  s.recovery.after = static_cast<int>(paramInt(p, c, "recover_after", 1, 10000));
  s.recovery.drive = static_cast<int>(paramInt(p, c, "recover_for", 1, 10000));
  s.estimate = paramBool(p, c, "estimate");
  refuseIdleSettings(s, c);
  validateShield(s, c);
  return s;
}

const std::map<std::string, ParamDoc>& shieldParamDocs() {
  static const std::map<std::string, ParamDoc> docs{
      {"shield", {"0", "1: follower shield: drive the leader's own command first, then its alternatives (a dqn: its actions by Q; others: the action table nearest to its command first), in a prediction world of the nominal follower model, restarted from what the leader senses, and take the first after which neither robot collides within the horizon"}},
      {"horizon", {"15", "with shield=1: decisions predicted per candidate (0.2 s each)"}},
      {"estimate", {"0", "with shield=1, 1: predict with the follower's delay estimated online from the perceived follower poses (the delay in [0, 8] whose nominal PD law best replays the last 5 decisions), instead of the nominal delay"}},

      {"candidates", {"40", "with shield=1: candidates tried, in the leader's order"}},
      {"hold", {"5", "with shield=1: decisions a candidate is held before the leader's own policy continues the prediction"}},
      {"rim_margin", {"0", "with shield=1: prefer candidates whose prediction keeps both robots this far from the map [m] (rim clearance), then any that avoids collisions"}},
      {"margin_lag", {"0", "with rim_margin or berth_rank > 0, > 0: a candidate that keeps the margin (or is the wider one of the berth window) is preferred only while its prediction ends no more than this behind the first collision-free candidate's along the map's reference path [m]"}},
      {"recover", {"0", "with shield=1, 1: stall recovery: when the leader gains under 0.3 m along the map's reference path in recover_after decisions, a pure-pursuit tracker drives that path at 0.3 m/s, backing toward a target behind it (each command vetted by the same prediction), for up to recover_for decisions or 1 m of progress"}},
      {"recover_after", {"25", "with recover=1: decisions without progress that make a stall"}},
      {"recover_for", {"25", "with recover=1: decisions the tracker drives at most per stall"}},
      {"wait", {"0", "with shield=1, > 0: while the pair is more than d_des + wait apart [m], try candidates no faster than the follower first"}},
      {"wait_speed", {"0", "with wait > 0: try candidates no faster than this first [m/s] (0: the follower's speed limit)"}},
      {"berth_rank", {"0", "with shield=1, > 0: berth window: among the first berth_rank candidates (the leader's order) that avoid collisions (and keep the rim margin), take the one whose follower keeps the widest predicted berth"}},
      {"berth", {"0.3", "with berth_rank > 0: the follower's rim clearance beyond which candidates are not told apart [m]"}},
      {"berth_pair", {"0", "with berth_rank > 0, 1: the berth is the least rim clearance of both robots, not of the follower alone"}},
      {"hurry", {"0", "with wait or berth_rank > 0, > 0: once this fraction of the episode's time limit has passed, the wait and the berth window are off"}},
      {"pace", {"0", "with wait > 0, 1: instead of trying slower candidates first, slow the chosen command along its own arc (v and w scaled) to no faster than wait_speed, in the predictions as well"}}};
  return docs;
}

std::unique_ptr<Controller> withShield(std::unique_ptr<Controller> leader, const Params& p, const std::string& c) {
  const ShieldSettings s = shieldSettings(p, c);
  if (!s.on) return leader;
  return std::make_unique<ShieldedController>(std::move(leader), s, c);
}

}  // namespace fb
