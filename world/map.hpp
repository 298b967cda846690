#pragma once
// Scenario maps: the room's obstacles, the gates the leader crosses in order, the goal and the
// start region. Stored as YAML files tagged `format: formation-bench-map/1` (SPEC section 2).
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "collision/geometry.hpp"

namespace fb {

/// A checkpoint segment the leader's centre must cross; gates are crossed in file order.
struct Gate {
  std::string name;
  Vec2 from{0, 0};
  Vec2 to{0, 0};
  double bonus = 0.0;  ///< reward added when the gate is crossed
  Vec2 midpoint() const { return 0.5 * (from + to); }
};

struct Goal {
  Vec2 position{0, 0};
  double tolerance_m = 0.3;  ///< reached when the leader's centre is this close
};

/// Ranges the episode starts are drawn from.
struct StartRegion {
  std::array<double, 2> x{1.0, 7.0};
  std::array<double, 2> y{1.0, 2.0};
  std::array<double, 2> yaw{0.785, 2.356};
  double follower_max_distance_m = 0.8;
};

struct Map {
  std::string name;
  Vec2 bounds_min{0, 0};  ///< where a robot may be: the room and the area beyond the door
  Vec2 bounds_max{9.5, 8.0};
  std::vector<Box> obstacles;
  std::vector<Gate> gates;
  Goal goal;
  StartRegion start;
};

/// A map file that cannot be used; the message names the file, the line where known, and what
/// is wrong.
class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kMapFormat = "formation-bench-map/1";

/// Parses and validates YAML text; `source` names it in errors.
Map parseMap(const std::string& yaml_text, const std::string& source);
/// Loads and validates a map file.
Map loadMap(const std::filesystem::path& path);
/// The first semantic problem of a map ("" when none); `section` receives the top-level key it
/// concerns (bounds, obstacles, gates, goal, start).
std::string findMapProblem(const Map& map, std::string* section);
/// Semantic checks (sizes, bounds, goal and start clear of obstacles); throws MapError.
void validateMap(const Map& map, const std::string& source);
/// YAML text of a map, readable by parseMap.
std::string mapToYaml(const Map& map);
/// Writes a map file atomically (temporary name, then rename).
void saveMap(const Map& map, const std::filesystem::path& path);

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so a reader
/// never sees half a file; the file is fsync'd before the rename and its folder after it, so a crash
/// right after leaves the old file or the whole new one. Throws std::runtime_error on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fb
