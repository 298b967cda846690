#include "world/formation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fb {

const char* formationName(FormationShape s) { return s == FormationShape::kWedge ? "wedge" : "chain"; }

FormationShape parseFormation(const std::string& name) {
  if (name == "chain") return FormationShape::kChain;
  if (name == "wedge") return FormationShape::kWedge;
  throw std::invalid_argument("formation must be chain or wedge (got '" + name + "')");
}

void validate(const FormationSettings& f) {
  if (f.followers < 1 || f.followers > kMaxFollowers)
    throw std::invalid_argument("followers must be in [1, " + std::to_string(kMaxFollowers) + "] (got " +
                                std::to_string(f.followers) + ")");
  auto length = [](double x, const char* name) {
    if (!std::isfinite(x) || x <= 0 || x > 3)
      throw std::invalid_argument(std::string("formation setting ") + name + " must be in (0, 3] m");
  };
  length(f.wedge_back_m, "wedge_back_m");
  length(f.wedge_lateral_m, "wedge_lateral_m");
  if (!std::isfinite(f.squeeze_margin_m) || f.squeeze_margin_m < 0 || f.squeeze_margin_m > 1)
    throw std::invalid_argument("formation setting squeeze_margin_m must be in [0, 1] m");
  if (!std::isfinite(f.squeeze_ramp_m) || f.squeeze_ramp_m <= 0 || f.squeeze_ramp_m > f.wedge_lateral_m)
    throw std::invalid_argument("formation setting squeeze_ramp_m must be in (0, wedge_lateral_m]");
}

double wedgeSqueeze(const FormationSettings& f, double clearance, double radius) {
  const double full = f.wedge_lateral_m + radius + f.squeeze_margin_m;
  return std::clamp((clearance - full + f.squeeze_ramp_m) / f.squeeze_ramp_m, 0.0, 1.0);
}

Vec2 slotOffset(const FormationSettings& f, double d, int k, double squeeze) {
  if (f.shape == FormationShape::kChain || k == 0) return {-d, 0.0};
  const Vec2 column{-(k + 1) * d, 0.0};
  const Vec2 wedge = k == 3 ? Vec2{-2 * d, 0.0} : Vec2{-f.wedge_back_m, k == 1 ? f.wedge_lateral_m : -f.wedge_lateral_m};
  return column + squeeze * (wedge - column);
}

}  // namespace fb
