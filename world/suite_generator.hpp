#pragma once
// The scenario-suite generator (SPEC section 8): rooms of 6 x 6 to 14 x 10 m split into two to
// four cells by 1-3 inner walls at any angle, each with one gap; the exit door in an outer wall
// of the last cell; 0-8 free-standing boxes in every cell; starts facing toward the first gate,
// away from it, or anywhere. A drawn room is kept only when it is feasible (feasibleSuiteRoom).
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "world/descriptors.hpp"
#include "world/map.hpp"

namespace fb {

/// What a drawn room contains, for the feature shares of the suite.
struct SuiteFeatures {
  double width_m = 0, height_m = 0;  ///< of the room, after its symmetry
  int inner_walls = 0;
  int tilted_walls = 0;               ///< inner walls more than 1 degree off the room's axes
  std::string door_wall;              ///< right, top, left or bottom, after the symmetry
  double door_m = 0, narrowest_gap_m = 0;
  int boxes = 0, start_room_boxes = 0, most_boxes_in_a_room = 0;
  std::string start_heading;          ///< toward (the first gate), away, or any
  int symmetry = 0;
  int attempts = 0;                   ///< rooms drawn until this one was feasible
};

struct SuiteRoom {
  Map map;
  SuiteFeatures features;
  ReferencePath path;
};

inline constexpr double kSuiteMinGap_m = 1.4, kSuiteMaxGap_m = 2.4;
inline constexpr double kSuiteMinDoor_m = 0.9, kSuiteMaxDoor_m = 1.6;
inline constexpr int kSuiteMaxBoxesPerRoom = 8;

/// The suite room of a seed: draws from a generator seeded by `seed` until a room is feasible
/// (in practice a few draws). Its name is "suite-" and the seed, zero-padded to 5 digits.
/// Seeds below 2^63 are the test half (make_maps, data/maps/suite); training draws its rooms
/// from trainingSuiteSeed, so no training room is a test room.
SuiteRoom suiteRoom(uint64_t seed);
inline Map suiteMap(uint64_t seed) { return suiteRoom(seed).map; }

/// A seed of the training half (top bit set), drawn from `rng`.
inline uint64_t trainingSuiteSeed(std::mt19937_64& rng) { return rng() | (uint64_t{1} << 63); }

/// Why a map is infeasible for any leader ("" when it is not): it fails validation, has no
/// reference path (referencePath), or its start region admits no fair start (section 1).
/// `path` receives the reference path.
std::string mapInfeasibility(const Map& map, ReferencePath* path);

/// The feasibility rule of SPEC section 8: the map validates, a reference path exists for the
/// leader's disc with a 0.1 m margin through every gate in order, it takes at most half the time
/// limit at the leader's top speed, and the start region admits a fair start (section 1).
/// Returns "" when feasible, else why not; `path` receives the reference path.
std::string feasibleSuiteRoom(const Map& map, ReferencePath* path);

/// A map moved by `offset` (obstacles, gates, goal, bounds and start region).
Map translateMap(const Map& map, const Vec2& offset);

/// A map enlarged `factor` times about the origin (the same building, larger): bounds, the
/// obstacles' centres and sizes, the gates, the goal and the start region's position ranges. What
/// is robot-sized stays: the goal's tolerance, the start headings and the follower's start
/// distance. Its name gains "-x" and the factor. Throws std::invalid_argument unless
/// validMapScale(factor).
Map scaleMap(const Map& map, double factor);
/// Whether scaleMap takes `factor`: finite and in [0.25, 8].
bool validMapScale(double factor);

}  // namespace fb

namespace fb {

/// The share of rooms showing each feature SPEC section 8 asks the suite to cover (one inner
/// wall, two, three, a tilted wall, a door in each outer wall, a box in the start room, a room
/// with 8 boxes, a room without boxes, a gap under 1.6 m, a door under 1.0 m, a room at least
/// 13 m long, one under 7 m, starts facing toward, away, any), in that order.
std::vector<std::pair<std::string, double>> featureShares(const std::vector<SuiteFeatures>& rooms);

}  // namespace fb
