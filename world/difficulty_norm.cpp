// The normalisation of the difficulty index and its bins, taken from the committed suite
// (data/maps/suite/index.csv): `python3 scripts/suite_norm.py data/maps/suite/index.csv` prints
// this table, and test_descriptors checks that it matches the committed index.
#include "world/descriptors.hpp"

namespace fb {

const std::array<MetricNorm, 9>& difficultyNorm() {
  // sign: +1 where a larger value makes a room harder. mean and std over the 300 suite rooms.
  static const std::array<MetricNorm, 9> norm{{
      {-1, 0.667631, 0.165299},  // closest_obstacle_m
      {-1, 2.662288, 0.353965},  // visibility_m
      {+1, 7.651854, 1.274341},  // dispersion
      {-1, 2.570109, 0.607494},  // characteristic_dimension_m
      {+1, 1.160836, 0.175486},  // tortuosity
      {+1, 10.134423, 2.505683},  // path_length_m
      {-1, 1.013349, 0.199584},  // narrowest_passage_m
      {+1, 2.753333, 0.778346},  // gates
      {+1, 2.101616, 1.480175},  // turning_rad
  }};
  return norm;
}

const std::array<double, kDifficultyBins - 1>& difficultyEdges() {
  // Quintiles of the suite's difficulty index.
  static const std::array<double, kDifficultyBins - 1> edges{-0.547240, -0.173720, 0.168320, 0.620080};
  return edges;
}

}  // namespace fb
