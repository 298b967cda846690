#pragma once
// The leader's discrete actions (paper 4.1.2): 5 linear x 8 angular velocities.
#include <string>
#include <vector>

#include "world/robots.hpp"

namespace fb {

struct ActionTable {
  std::string name;              ///< "golden" or "even"
  std::vector<Command> actions;  ///< index -> (v, w)
  int size() const { return static_cast<int>(actions.size()); }
};

/// v in {0, 0.5 phi^-3, 0.5 phi^-2, 0.5 phi^-1, 0.5}, w in {+-phi^-3, +-phi^-2, +-phi^-1, +-1}
/// (eq. 3-4); index = i_v * 8 + i_w with w ordered from -1 to +1.
ActionTable goldenRatioActions();
/// The ablation: 5 v evenly spaced over [0, 0.5], 8 w evenly spaced over [-1, 1].
ActionTable evenlySpacedActions();
/// The table's fastest linear speed [m/s].
double topSpeed(const ActionTable& table);
/// The table with every linear speed above `max_v` [m/s] lowered to it (a leader no faster than
/// its follower), named "<name>@<max_v>"; unchanged, name and all, when no speed exceeds it.
ActionTable cappedSpeed(ActionTable table, double max_v);
/// By name: "golden", "even", or either capped as "golden@0.4" (cappedSpeed); throws
/// std::invalid_argument otherwise.
ActionTable actionTable(const std::string& name);

}  // namespace fb
