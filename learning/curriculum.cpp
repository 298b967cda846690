#include "learning/curriculum.hpp"

#include <cmath>
#include <stdexcept>

#include "world/clutter_generator.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace fb {

void validate(const CurriculumSettings& s) {
  if (!(s.phase1_end >= 0 && s.phase1_end <= s.phase2_end && s.phase2_end <= 1))
    throw std::invalid_argument("curriculum phases must satisfy 0 <= phase1_end <= phase2_end <= 1");
  for (double d : {s.phase1_pair_collision_m, s.final_pair_collision_m, s.start_gap_m, s.final_gap_m,
                   s.start_door_m, s.final_door_m})
    if (!std::isfinite(d) || d <= 0) throw std::invalid_argument("curriculum distances must be positive");
}

CurriculumSettings::Family curriculumFamily(const std::string& name) {
  if (name == "paper" || name == "spec") return CurriculumSettings::Family::kPaper;
  if (name == "varied") return CurriculumSettings::Family::kVaried;
  if (name == "suite") return CurriculumSettings::Family::kSuite;
  if (name == "clutter") return CurriculumSettings::Family::kClutter;
  throw std::invalid_argument("--layouts must be paper (or spec), varied, suite or clutter (got '" + name + "')");
}

Map validationMap(CurriculumSettings::Family family, uint64_t seed) {
  switch (family) {
    case CurriculumSettings::Family::kVaried: return variedMap(seed);
    case CurriculumSettings::Family::kSuite: return suiteMap(seed | (uint64_t{1} << 63));  // never a test room
    case CurriculumSettings::Family::kClutter: return clutterMap(seed | (uint64_t{1} << 63));
    default: return generalizationMap(seed);
  }
}

const char* familyValidationName(CurriculumSettings::Family family) {
  switch (family) {
    case CurriculumSettings::Family::kVaried: return "varied";
    case CurriculumSettings::Family::kSuite: return "suite";
    case CurriculumSettings::Family::kClutter: return "clutter";
    default: return "generalization";
  }
}

EpisodeConfig curriculumEpisode(const CurriculumSettings& s, int64_t episode, int64_t total,
                                std::mt19937_64& rng) {
  EpisodeConfig c;
  const double e = static_cast<double>(episode), n = static_cast<double>(std::max<int64_t>(total, 1));
  const double p1 = s.phase1_end * n, p2 = s.phase2_end * n;
  if (e < p1) {
    c.phase = 1;
    c.d_collision_m = s.phase1_pair_collision_m;
    RoomParams p = fixedRoom("easy");
    p.gap_width_m = s.start_gap_m;
    p.door_width_m = s.start_door_m;
    c.map = buildRoom(p);
  } else if (e < p2) {
    c.phase = 2;
    const double f = p2 > p1 ? (e - p1) / (p2 - p1) : 1.0;
    c.progress = f;
    c.d_collision_m = s.phase1_pair_collision_m + f * (s.final_pair_collision_m - s.phase1_pair_collision_m);
    const double gap = s.start_gap_m + f * (s.final_gap_m - s.start_gap_m);
    const double door = s.start_door_m + f * (s.final_door_m - s.start_door_m);
    c.map = s.family != CurriculumSettings::Family::kPaper ? sampleVariedRoom(rng, f, gap, door)
                             : buildRoom(sampleRandomisedRoom(rng, f, gap, door));
  } else {
    c.phase = 3;
    c.progress = 1.0;
    c.d_collision_m = s.final_pair_collision_m;
    switch (s.family) {
      case CurriculumSettings::Family::kPaper:
        c.map = buildRoom(sampleGeneralizationRoom(rng, s.final_gap_m, s.final_door_m));
        break;
      case CurriculumSettings::Family::kVaried:
        c.map = sampleVariedRoom(rng, 1.0, s.final_gap_m, s.final_door_m);
        break;
      case CurriculumSettings::Family::kSuite:
        c.map = suiteMap(trainingSuiteSeed(rng));
        break;
      case CurriculumSettings::Family::kClutter:  // one episode in two: from the training half of each
        c.map = episode % 2 ? clutterMap(trainingSuiteSeed(rng)) : suiteMap(trainingSuiteSeed(rng));
        break;
    }
  }
  return c;
}

}  // namespace fb
