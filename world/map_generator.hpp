#pragma once
// The room of SPEC section 1 built from a handful of parameters: the fixed easy/medium/hard maps,
// the seeded generalization maps, and the curriculum's partly randomised maps.
#include <cstdint>
#include <random>

#include "world/map.hpp"

namespace fb {

/// Which wall of the upper room holds the exit door.
enum class DoorWall { kRight, kTop };

/// The free parameters of the room: an 8 x 8 m box, a horizontal inner wall with one gap and an
/// exit door above it, in the right wall (SPEC section 1) or, for the varied layouts, the top wall.
struct RoomParams {
  double wall_y_m = 4.0;        ///< centre line of the inner wall
  double gap_center_x_m = 4.0;  ///< centre of the gap in the inner wall
  double gap_width_m = 2.0;
  DoorWall door_wall = DoorWall::kRight;
  double door_center_y_m = 6.0;  ///< centre of a door in the right wall (x = 8)
  double door_center_x_m = 4.0;  ///< centre of a door in the top wall (y = 8)
  double door_width_m = 1.0;
  std::string name = "room";
};

inline constexpr double kRoomSize_m = 8.0;
inline constexpr double kWallThickness_m = 0.1;
inline constexpr double kGoalBeyondDoor_m = 0.7;
inline constexpr double kOpeningMargin_m = 0.5;  ///< openings stay this far from other walls

/// Builds the map of a room; throws std::invalid_argument if the openings do not fit.
Map buildRoom(const RoomParams& p);

/// easy (gap 3.0, door 2.0), medium (2.5, 1.5), hard (2.0, 1.0); throws for other names.
RoomParams fixedRoom(const std::string& name);

/// A generalization room (SPEC section 1) with the given opening widths: wall y uniform in
/// [3, 5], gap and door centres uniform within the margins.
RoomParams sampleGeneralizationRoom(std::mt19937_64& rng, double gap_width_m = 2.0,
                                    double door_width_m = 1.0);

/// Domain randomisation of strength s in [0, 1]: every position parameter moves from the fixed
/// layout (wall 4.0, gap 4.0, door 6.0) toward a generalization draw by the fraction s.
RoomParams sampleRandomisedRoom(std::mt19937_64& rng, double strength, double gap_width_m,
                                double door_width_m);

/// The generalization map of a seed, as `make_maps` and `compare --maps generalization` use.
Map generalizationMap(uint64_t seed);

/// The map under one of the 8 symmetries of a square about `centre`: `symmetry % 4` quarter
/// turns counter-clockwise, applied after a mirror in the vertical line through `centre` when
/// `symmetry >= 4`. Obstacles, gates, goal, bounds and the start region (its heading range
/// included) move together; symmetry 0 returns the map unchanged.
Map transformMap(const Map& map, int symmetry, Vec2 centre = {0.5 * kRoomSize_m, 0.5 * kRoomSize_m});

/// Varied-layout domain randomisation of strength s in [0, 1]: with probability s the door moves
/// to the top wall (one time in three) and the room takes one of its 8 symmetries at random;
/// otherwise this is sampleRandomisedRoom's room as it is.
Map sampleVariedRoom(std::mt19937_64& rng, double strength, double gap_width_m, double door_width_m);

/// The varied-layout map of a seed (`compare --maps varied`, `make_maps --layout varied`): a
/// generalization room whose door is in the top wall one time in three, under a random symmetry.
Map variedMap(uint64_t seed);

}  // namespace fb
