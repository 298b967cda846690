// The controllers `compare` knows. To add one: write a class implementing fb::Controller, then
// add one entry below (name, description, parameters with defaults, factory).
#include "baselines/apf_controller.hpp"
#include "eval/registry.hpp"
#include "learning/dqn_controller.hpp"
#include "planners/ompl_controller.hpp"
#include "planners/reeds_shepp_planner.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace fb {
namespace {

/// Refuses a `dqn` shield setting that would change nothing, so that a misspelt study does not
/// run silently as another: every shield setting needs shield=1, and a setting that modifies
/// another (wait_speed and pace the wait, berth and berth_pair the berth window, ...) needs it on.
void refuseIdleSettings(const ShieldSettings& s) {
  const ShieldSettings d;
  struct Setting {
    const char* key;
    bool set;          ///< differs from its default
    bool modifies;     ///< what it modifies is on (true for the settings that modify nothing else)
    const char* needs; ///< what it modifies, as the error names it
  };
  const bool waits = s.wait_m > 0, window = s.berth_q > 0, recovers = s.recovery.on;
  const Setting settings[] = {
      {"horizon", s.horizon != d.horizon, true, ""},
      {"candidates", s.candidates != d.candidates, true, ""},
      {"hold", s.hold != d.hold, true, ""},
      {"wait", s.wait_m != d.wait_m, true, ""},
      {"wait_speed", s.wait_speed_mps != d.wait_speed_mps, waits, "wait > 0"},
      {"pace", s.pace, waits, "wait > 0"},
      {"margin", s.margin_m != d.margin_m, true, ""},
      {"margin_lag", s.margin_lag_m != d.margin_lag_m, s.margin_m > 0 || window, "margin > 0 or berth_q > 0"},
      {"berth_q", s.berth_q != d.berth_q, true, ""},
      {"berth", s.berth_m != d.berth_m, window, "berth_q > 0"},
      {"berth_pair", s.berth_pair, window, "berth_q > 0"},
      {"hurry", s.hurry != d.hurry, waits || window, "wait > 0 or berth_q > 0"},
      {"recover", recovers, true, ""},
      {"recover_after", s.recovery.after != d.recovery.after, recovers, "recover=1"},
      {"recover_for", s.recovery.drive != d.recovery.drive, recovers, "recover=1"},
  };
  for (const Setting& x : settings) {
    const char* needs = !x.set ? nullptr : !s.on ? "shield=1" : !x.modifies ? x.needs : nullptr;
    if (needs) throw std::invalid_argument(std::string("dqn: parameter ") + x.key + "= needs " + needs);
  }
}

/// The `dqn` shield's parameters.
ShieldSettings shieldSettings(const Params& p) {
  ShieldSettings s;
  s.on = paramBool(p, "dqn", "shield");
  s.horizon = static_cast<int>(paramInt(p, "dqn", "horizon", 1, 400));
  s.candidates = static_cast<int>(paramInt(p, "dqn", "candidates", 1, 1024));
  s.hold = static_cast<int>(paramInt(p, "dqn", "hold", 1, 400));
  s.wait_m = paramDouble(p, "dqn", "wait", 0, 10);
  s.wait_speed_mps = paramDouble(p, "dqn", "wait_speed", 0, 1);
  s.pace = paramBool(p, "dqn", "pace");
  s.berth_q = paramDouble(p, "dqn", "berth_q", 0, 1000);
  s.berth_m = paramDouble(p, "dqn", "berth", 0, 1);
  s.berth_pair = paramBool(p, "dqn", "berth_pair");
  s.hurry = paramDouble(p, "dqn", "hurry", 0, 1);
  s.margin_m = paramDouble(p, "dqn", "margin", 0, 1);
  s.margin_lag_m = paramDouble(p, "dqn", "margin_lag", 0, 10);
  s.recovery.on = paramBool(p, "dqn", "recover");
  s.recovery.after = static_cast<int>(paramInt(p, "dqn", "recover_after", 1, 10000));
  s.recovery.drive = static_cast<int>(paramInt(p, "dqn", "recover_for", 1, 10000));
  refuseIdleSettings(s);
  return s;
}

std::string plannerList() {
  std::string out;
  for (const auto& n : omplPlannerNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

ControllerRegistry builtinControllers() {
  ControllerRegistry r;
  r.add({"dqn", "the trained Dueling DQN leader (greedy)",
         {{"model", {"", "model file (empty: --model, whose default is data/models/leader.pt)"}},
          {"shield", {"0", "1: follower shield: drive the best-Q actions first in a copy of the world (the same delayed PD follower) and take the first after which neither robot collides within the horizon"}},
          {"horizon", {"15", "with shield=1: decisions predicted per candidate"}},
          {"candidates", {"40", "with shield=1: actions tried, best Q first (all of them when it exceeds the action table)"}},
          {"hold", {"5", "with shield=1: decisions a candidate is held before the network's greedy actions"}},
          {"margin", {"0", "with shield=1: prefer candidates whose prediction keeps both robots this far from the map [m] (rim clearance), then any that avoids collisions"}},
          {"margin_lag", {"0", "with margin or berth_q > 0, > 0: a candidate that keeps the margin (or is the wider one of the berth window) is preferred only while its prediction ends no more than this behind the first collision-free candidate's along the map's reference path [m]"}},
          {"recover", {"0", "with shield=1, 1: stall recovery: when the leader gains under 0.3 m along the map's reference path in recover_after decisions, a pure-pursuit tracker drives that path at 0.3 m/s, backing toward a target behind it (each command vetted by the same prediction), for up to recover_for decisions or 1 m of progress"}},
          {"recover_after", {"25", "with recover=1: decisions without progress that make a stall"}},
          {"recover_for", {"25", "with recover=1: decisions the tracker drives at most per stall"}},
          {"wait", {"0", "with shield=1, > 0: while the pair is more than d_des + wait apart [m], try actions no faster than the follower first"}},
          {"wait_speed", {"0", "with wait > 0: try actions no faster than this first [m/s] (0: the follower's speed limit)"}},
          {"berth_q", {"0", "with shield=1, > 0: among the candidates that avoid collisions (and keep the margin) whose Q is within this of the best's, take the one whose follower keeps the widest predicted berth"}},
          {"berth", {"0.3", "with berth_q > 0: the follower's rim clearance beyond which candidates are not told apart [m]"}},
          {"berth_pair", {"0", "with berth_q > 0, 1: the berth is the least rim clearance of both robots, not of the follower alone"}},
          {"hurry", {"0", "with wait or berth_q > 0, > 0: once this fraction of the episode's time limit has passed, the wait and the berth window are off"}},
          {"pace", {"0", "with wait > 0, 1: instead of trying slower actions first, slow the chosen action along its own arc (v and w scaled) to no faster than wait_speed, in the predictions as well"}},
          {"reach", {"0", "> 0: the network sees a waypoint or goal farther than this as this far, in the same direction [m] (for rooms larger than its training rooms); 0: as it is"}}},
         [](const Params& p, const ControllerContext& ctx) -> std::unique_ptr<Controller> {
           return std::make_unique<DqnController>(dqnModelPath(p, ctx), shieldSettings(p), paramDouble(p, "dqn", "reach", 0, 100));
         }});
  r.add({"apf", "Artificial Potential Field: pull to the goal, push from LiDAR returns and clearance",
         {{"waypoints", {"0", "1: pull toward the next gate instead of the goal"}},
          {"path", {"0", "1: pull toward a point ahead on the map's reference path (path guidance)"}},
          {"lookahead", {"1.5", "with path=1: how far ahead on the path [m]"}},
          {"path_margin", {"0.1", "with path=1: clearance the path keeps beyond the leader's radius, where it can [m]"}},
          {"k_att", {"1.0", "attractive gain"}},
          {"k_rep", {"0.02", "LiDAR repulsion gain"}},
          {"k_map", {"0.05", "clearance repulsion gain"}},
          {"influence", {"0.8", "repulsion range [m]"}},
          {"v_max", {"0.4", "cruise speed [m/s]"}}},
         [](const Params& p, const ControllerContext&) -> std::unique_ptr<Controller> {
           ApfSettings s;
           s.waypoints = paramBool(p, "apf", "waypoints");
           s.path = paramBool(p, "apf", "path");
           s.lookahead_m = paramDouble(p, "apf", "lookahead", 0.05, 10.0);
           s.path_margin_m = paramDouble(p, "apf", "path_margin", 0.0, 1.0);
           s.k_att = paramDouble(p, "apf", "k_att", 1e-6, 1e6);
           s.k_rep = paramDouble(p, "apf", "k_rep", 0, 1e6);
           s.k_map = paramDouble(p, "apf", "k_map", 0, 1e6);
           s.influence_m = paramDouble(p, "apf", "influence", 0.05, 3.0);
           s.v_max_mps = paramDouble(p, "apf", "v_max", 0.01, 0.5);
           return std::make_unique<ApfController>(s);
         }});
  r.add({"ompl", "OMPL Reeds-Shepp plan (turning radius 0.5 m) tracked by pure pursuit",
         {{"planner", {"RRTstar", "an OMPL geometric planner that can be seeded: " + plannerList()}},
          {"time", {"60", "wall-clock safety cap per plan [s]; the checks budget binds first, so results do not depend on the machine's load"}},
          {"checks", {"1000", "budget per plan: termination-condition checks (once per main-loop pass; RRT*: one per sample)"}},
          {"radius", {"0.5", "turning radius [m]"}},
          {"margin", {"0.05", "clearance the leader keeps beyond its radius [m]"}},
          {"follower_aware", {"0", "1: the follower's virtual target must keep clearance too"}},
          {"follower_clearance", {"0.25", "centre clearance of the virtual target [m]"}},
          {"simplify", {"1", "OMPL path simplification"}},
          {"rs_solver", {"fast", "Reeds-Shepp distances: fast (default), exact (OMPL's plans bit for bit, 2x slower), ompl (OMPL's defaults, about 10x slower)"}},
          {"lookahead", {"0.35", "pure-pursuit lookahead [m]"}},
          {"speed", {"0.4", "cruise speed [m/s]"}},
          {"replan", {"0.3", "replan when this far off the path [m]"}},
          {"predict", {"0", "1: predict the follower: drive each plan first in a copy of the world (the same delayed PD follower) and plan again with the next seed when it ends in a collision"}},
          {"predict_attempts", {"6", "plans tried per (re)plan when predictions fail"}}},
         [](const Params& p, const ControllerContext&) -> std::unique_ptr<Controller> {
           OmplSettings s;
           s.planner.planner = p.at("planner");
           s.planner.time_s = paramDouble(p, "ompl", "time", 1e-3, 600);
           s.planner.ptc_checks = paramInt(p, "ompl", "checks", 1, 100000000);
           s.planner.turning_radius_m = paramDouble(p, "ompl", "radius", 0.01, 10);
           s.planner.margin_m = paramDouble(p, "ompl", "margin", 0, 1);
           s.planner.follower_aware = paramBool(p, "ompl", "follower_aware");
           s.planner.follower_clearance_m = paramDouble(p, "ompl", "follower_clearance", 0, 2);
           s.planner.simplify = paramBool(p, "ompl", "simplify");
           s.planner.rs_solver = p.at("rs_solver");
           s.tracker.lookahead_m = paramDouble(p, "ompl", "lookahead", 0.05, 3);
           s.tracker.v_nominal_mps = paramDouble(p, "ompl", "speed", 0.05, 0.5);
           s.replan_deviation_m = paramDouble(p, "ompl", "replan", 0.05, 10);
           s.predict_follower = paramBool(p, "ompl", "predict");
           s.predict_attempts = paramInt(p, "ompl", "predict_attempts", 1, 100);
           return std::make_unique<OmplController>(s);
         }});
  return r;
}

}  // namespace fb
