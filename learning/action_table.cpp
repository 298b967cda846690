#include "learning/action_table.hpp"

#include <cmath>
#include <stdexcept>

namespace fb {
namespace {
ActionTable combine(std::string name, const std::vector<double>& vs, const std::vector<double>& ws) {
  ActionTable t{std::move(name), {}};
  for (double v : vs)
    for (double w : ws) t.actions.push_back({v, w});
  return t;
}
}  // namespace

ActionTable goldenRatioActions() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  const double p1 = 1 / phi, p2 = p1 / phi, p3 = p2 / phi;
  return combine("golden", {0.0, 0.5 * p3, 0.5 * p2, 0.5 * p1, 0.5},
                 {-1.0, -p1, -p2, -p3, p3, p2, p1, 1.0});
}

ActionTable evenlySpacedActions() {
  std::vector<double> vs, ws;
  for (int i = 0; i < 5; ++i) vs.push_back(0.5 * i / 4.0);
  for (int i = 0; i < 8; ++i) ws.push_back(-1.0 + 2.0 * i / 7.0);
  return combine("even", vs, ws);
}

ActionTable actionTable(const std::string& name) {
  if (name == "golden") return goldenRatioActions();
  if (name == "even") return evenlySpacedActions();
  throw std::invalid_argument("unknown action table '" + name + "' (known: golden, even)");
}

}  // namespace fb
