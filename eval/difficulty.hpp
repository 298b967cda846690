#pragma once
// Episodes by map difficulty (SPEC section 8): each episode's map descriptors, its BARN-style
// score, and success per difficulty bin with 95% intervals.
#include <optional>
#include <vector>

#include "eval/evaluator.hpp"
#include "world/descriptors.hpp"

namespace fb {

/// The descriptors of every episode's map, each distinct map described once: a file or folder
/// set's maps, or one generated map per episode. Throws NoReferencePath (one line naming the map
/// and the gate it cannot reach) when a map has no reference path: such a map is infeasible.
std::vector<std::optional<MapDescriptors>> describeEpisodes(const MapSet& maps, int episodes, uint64_t seed,
                                                            int threads);

/// Sets each result's descriptors and BARN-style score (reference time at `v_max_mps`).
void attachDescriptors(std::vector<EpisodeResult>& results, const std::vector<std::optional<MapDescriptors>>& d,
                       double v_max_mps);

/// Success per difficulty bin of the episodes that have descriptors (bins with no episode left out).
std::vector<DifficultyBinStats> byDifficulty(const std::vector<EpisodeResult>& results);

}  // namespace fb
