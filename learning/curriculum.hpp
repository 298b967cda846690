#pragma once
// The three-phase curriculum with progressive domain randomisation (paper 5.1.1, SPEC section 4):
// phase 1 the easy room with a relaxed pair-collision distance; phase 2 the gap and door narrow
// and the layout randomisation grows linearly; phase 3 a fresh generalization room every reset
// (or, for the varied and suite families, rooms of those families).
#include <cstdint>
#include <random>

#include "world/map.hpp"
#include <string>

namespace fb {

struct CurriculumSettings {
  double phase1_end = 0.25;           ///< fraction of the episodes in phase 1 (10k of 40k)
  double phase2_end = 0.75;           ///< end of phase 2 as a fraction (30k of 40k)
  double phase1_pair_collision_m = 0.35;
  double final_pair_collision_m = 0.50;
  double start_gap_m = 3.0, final_gap_m = 2.0;
  double start_door_m = 2.0, final_door_m = 1.0;
  /// The room family of phases 2 and 3. kPaper: the paper's rooms. kVaried: the door may sit in
  /// the top wall and the room takes one of its 8 symmetries (sampleVariedRoom), with the
  /// randomisation strength as the probability. kSuite: phase 2 as kVaried, phase 3 scenario-suite
  /// rooms (SPEC section 8) from the generator's training half, never a committed test room.
  /// kClutter: the suite's curriculum whose phase 3 alternates suite rooms and clutter worlds.
  enum class Family { kPaper, kVaried, kSuite, kClutter };
  Family family = Family::kPaper;
};

struct EpisodeConfig {
  int phase = 1;
  double progress = 0.0;      ///< within phase 2: 0 -> 1 (randomisation strength)
  double d_collision_m = 0.5;
  Map map;
};

/// The map and pair-collision distance for episode `episode` of `total`.
EpisodeConfig curriculumEpisode(const CurriculumSettings& s, int64_t episode, int64_t total,
                                std::mt19937_64& rng);

/// paper (or spec), varied, suite; throws std::invalid_argument for another name.
CurriculumSettings::Family curriculumFamily(const std::string& name);

/// The map of a family that validation uses for `seed`: a generalization, varied or suite room.
Map validationMap(CurriculumSettings::Family family, uint64_t seed);
/// generalization, varied or suite: the family's validation map set, by its compare name.
const char* familyValidationName(CurriculumSettings::Family family);

/// Throws std::invalid_argument naming the first bad field.
void validate(const CurriculumSettings& s);

}  // namespace fb
