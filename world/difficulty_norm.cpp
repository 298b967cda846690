// The normalisation of the difficulty index and its bins, taken from the committed suite
// (data/maps/suite/index.csv): `python3 scripts/suite_norm.py data/maps/suite/index.csv` prints
// this table, and test_descriptors checks that it matches the committed index.
#include "world/descriptors.hpp"

namespace fb {

const std::array<MetricNorm, 9>& difficultyNorm() {
  // sign: +1 where a larger value makes a room harder. mean and std over the 300 suite rooms.
  static const std::array<MetricNorm, 9> norm{{
      {-1, 0.705506, 0.162146},  // closest_obstacle_m
      {-1, 2.717107, 0.369635},  // visibility_m
      {+1, 7.392227, 1.301407},  // dispersion
      {-1, 2.723276, 0.594850},  // characteristic_dimension_m
      {+1, 1.162214, 0.177041},  // tortuosity
      {+1, 10.197495, 2.574254},  // path_length_m
      {-1, 1.053110, 0.269493},  // narrowest_passage_m
      {+1, 2.733333, 0.776030},  // gates
      {+1, 1.917987, 1.434732},  // turning_rad
  }};
  return norm;
}

const std::array<double, kDifficultyBins - 1>& difficultyEdges() {
  // Quintiles of the suite's difficulty index.
  static const std::array<double, kDifficultyBins - 1> edges{-0.589960, -0.148200, 0.159340, 0.519220};
  return edges;
}

}  // namespace fb
