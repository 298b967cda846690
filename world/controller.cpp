#include "world/controller.hpp"

namespace fb {

const char* controlStatusName(ControlStatus s) {
  switch (s) {
    case ControlStatus::kOk: return "";
    case ControlStatus::kStuck: return "stuck";
    case ControlStatus::kOscillating: return "oscillating";
    case ControlStatus::kNoPlan: return "no_plan";
  }
  return "?";
}

void startEpisode(Controller& c, const FormationEnv& env, uint64_t seed) {
  const NominalModel model(env.settings());
  const LeaderView view = env.view();
  c.start({model, view, seed});
}

}  // namespace fb
