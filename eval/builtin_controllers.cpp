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
          {"reach", {"0", "> 0: the network sees a waypoint or goal farther than this as this far, in the same direction [m] (for rooms larger than its training rooms); 0: as it is"}}},
         [](const Params& p, const ControllerContext& ctx) -> std::unique_ptr<Controller> {
           return std::make_unique<DqnController>(dqnModelPath(p, ctx), paramDouble(p, "dqn", "reach", 0, 100));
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
          {"predict", {"0", "1: predict the follower: drive each plan first in a prediction world (the nominal follower model, restarted from what the leader senses) and plan again with the next seed when it ends in a collision"}},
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
