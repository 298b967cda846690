#include "world/action_table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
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

double topSpeed(const ActionTable& table) {
  double top = 0;
  for (const Command& c : table.actions) top = std::max(top, c.v);
  return top;
}

ActionTable cappedSpeed(ActionTable table, double max_v) {
  if (!(std::isfinite(max_v) && max_v > 0)) throw std::invalid_argument("an action table's speed cap must be positive");
  bool capped = false;
  for (Command& c : table.actions)
    if (c.v > max_v) c.v = max_v, capped = true;
  if (capped) {
    std::ostringstream os;
    os << table.name << '@' << std::setprecision(6) << max_v;
    table.name = os.str();
  }
  return table;
}

ActionTable actionTable(const std::string& name) {
  const auto unknown = [&] {
    return std::invalid_argument("unknown action table '" + name + "' (known: golden, even, or either capped as golden@0.4)");
  };
  const size_t at = name.find('@');
  const std::string base = name.substr(0, at);
  if (base != "golden" && base != "even") throw unknown();
  ActionTable t = base == "golden" ? goldenRatioActions() : evenlySpacedActions();
  if (at == std::string::npos) return t;
  const std::string cap = name.substr(at + 1);
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cap, &used);
  } catch (const std::exception&) {
    throw unknown();
  }
  if (used != cap.size() || !std::isfinite(v) || v <= 0) throw unknown();
  t = cappedSpeed(std::move(t), v);
  if (t.name == base) throw unknown();  // a cap that lowers nothing is the plain table's name
  return t;
}

}  // namespace fb
