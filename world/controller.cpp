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

}  // namespace fb
