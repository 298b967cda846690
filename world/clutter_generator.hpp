#pragma once
// Dense clutter (after BARN's generator, Perille et al. 2020): a long world of many small
// obstacles grown by a cellular automaton into irregular blobs, with a corridor carved from the
// start to the goal so that the pair can always pass.
#include <cstdint>

#include "world/map.hpp"

namespace fb {

/// The draw of one clutter world; every field has the range its seed draws it from.
struct ClutterParams {
  double width_m = 4.5;      ///< [4.5, 6]: the world's width (its bounds are its walls)
  double length_m = 10.5;    ///< [10.5, 12]: start to the goal's end
  double cell_m = 0.15;      ///< the automaton's cell, the obstacles' grain
  double fill = 0.41;        ///< [0.36, 0.46]: the cells first filled at random (sparse to dense)
  int smoothing = 3;         ///< [2, 4]: automaton steps (a cell fills with 5 of its 8 neighbours
                             ///< filled and stays filled with 4)
  double corridor_m = 0.85;  ///< [0.7, 1.0]: the width of the corridor carved start to goal
};

/// The seed's parameters (what clutterMap(seed) builds).
ClutterParams drawClutterParams(uint64_t seed);
/// The world of `p` with the automaton and corridor drawn from `seed`: obstacles as the fewest
/// rectangles of filled cells (greedy), full-width gates every 2.5 m, the goal at the far end.
/// Not checked for feasibility (clutterMap is).
Map buildClutter(const ClutterParams& p, uint64_t seed);
/// The clutter world of a seed, named "clutter-" and the seed zero-padded to 5 digits: draws
/// until the world is feasible (a reference path for the pair, a fair start). Seeds below 2^63
/// are the test half (data/maps/clutter); training draws with the top bit set.
Map clutterMap(uint64_t seed);

}  // namespace fb
