#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "world/map.hpp"
#include "world/map_generator.hpp"

namespace fb {
namespace {

std::filesystem::path dataDir() {
  const char* d = std::getenv("FB_DATA_DIR");
  return d ? std::filesystem::path(d) : std::filesystem::path("data");
}

const char* kValid = R"(format: formation-bench-map/1
name: tiny
bounds: {min: [0.0, 0.0], max: [4.0, 4.0]}
obstacles:
  - {center: [2.0, 2.0], size: [1.0, 0.2], yaw: 0.3}
gates:
  - {name: g, from: [1.0, 3.0], to: [3.0, 3.0], bonus: 5}
goal: {position: [2.0, 3.5], tolerance: 0.3}
start:
  leader: {x: [1.0, 3.0], y: [0.5, 1.0], yaw: [0.0, 1.0]}
  follower_max_distance: 0.8
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// Expects parseMap to fail with a message containing every fragment.
void expectRejected(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parseMap(text, "bad.yaml");
    FAIL() << "accepted a bad map";
  } catch (const MapError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.yaml", 0), 0u) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg << " lacks " << f;
  }
}

TEST(MapFile, ParsesValidMap) {
  const Map m = parseMap(kValid, "tiny.yaml");
  EXPECT_EQ(m.name, "tiny");
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(m.obstacles[0].yaw_rad, 0.3);
  ASSERT_EQ(m.gates.size(), 1u);
  EXPECT_DOUBLE_EQ(m.gates[0].bonus, 5.0);
  EXPECT_DOUBLE_EQ(m.goal.tolerance_m, 0.3);
  EXPECT_DOUBLE_EQ(m.start.follower_max_distance_m, 0.8);
}

TEST(MapFile, RoundTripKeepsEveryField) {
  const Map a = buildRoom(fixedRoom("hard"));
  const Map b = parseMap(mapToYaml(a), "rt");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_NEAR((a.obstacles[i].center - b.obstacles[i].center).norm(), 0, 1e-9);
    EXPECT_NEAR((a.obstacles[i].size - b.obstacles[i].size).norm(), 0, 1e-9);
  }
  ASSERT_EQ(a.gates.size(), b.gates.size());
  EXPECT_EQ(b.gates[1].name, "door");
  EXPECT_NEAR((a.goal.position - b.goal.position).norm(), 0, 1e-9);
  EXPECT_NEAR(a.start.yaw[1], b.start.yaw[1], 1e-9);
  EXPECT_EQ(mapToYaml(a), mapToYaml(b));
}

TEST(MapFile, SaveAndLoadFile) {
  const auto path = std::filesystem::temp_directory_path() / "fb_map_roundtrip.yaml";
  const Map a = generalizationMap(42);
  saveMap(a, path);
  const Map b = loadMap(path);
  EXPECT_EQ(mapToYaml(a), mapToYaml(b));
  std::filesystem::remove(path);
}

TEST(MapFile, ShippedMapsMatchTheGenerator) {
  for (const char* name : {"easy", "medium", "hard"}) {
    const Map shipped = loadMap(dataDir() / "maps" / (std::string(name) + ".yaml"));
    EXPECT_EQ(mapToYaml(shipped), mapToYaml(buildRoom(fixedRoom(name)))) << name;
  }
  const Map hard = loadMap(dataDir() / "maps" / "hard.yaml");
  EXPECT_NEAR((hard.gates[0].to - hard.gates[0].from).norm(), 2.0, 1e-12);
  EXPECT_NEAR((hard.gates[1].to - hard.gates[1].from).norm(), 1.0, 1e-12);
  EXPECT_NEAR(hard.goal.position.x(), 8.7, 1e-12);
}

TEST(MapFile, AcceptsManyGatesAndDoorInAnotherWall) {
  std::string text = replaced(kValid, "gates:\n  - {name: g, from: [1.0, 3.0], to: [3.0, 3.0], bonus: 5}",
                              "gates:\n  - {name: a, from: [1.0, 3.0], to: [3.0, 3.0], bonus: 5}\n"
                              "  - {name: b, from: [0.0, 3.2], to: [0.0, 3.8]}\n"
                              "  - {name: c, from: [3.0, 3.9], to: [3.5, 3.9], bonus: 1}");
  const Map m = parseMap(text, "many.yaml");
  EXPECT_EQ(m.gates.size(), 3u);
  EXPECT_DOUBLE_EQ(m.gates[1].bonus, 0.0);
}

TEST(MapFile, RejectsMissingFile) {
  EXPECT_THROW(loadMap("/nonexistent/map.yaml"), MapError);
}
TEST(MapFile, RejectsMalformedYamlWithLine) {
  expectRejected("format: formation-bench-map/1\nname: [unclosed\n", {"malformed YAML", ":"});
}
TEST(MapFile, RejectsWrongFormatTag) {
  expectRejected(replaced(kValid, "formation-bench-map/1", "formation-bench-map/9"), {"bad.yaml:1:", "format tag"});
}
TEST(MapFile, RejectsMissingField) {
  expectRejected(replaced(kValid, "goal: {position: [2.0, 3.5], tolerance: 0.3}\n", ""), {"missing field 'goal'"});
}
TEST(MapFile, RejectsNonFiniteNumber) {
  expectRejected(replaced(kValid, "yaw: 0.3", "yaw: .nan"), {"bad.yaml:5:", "finite"});
}
TEST(MapFile, RejectsNegativeSize) {
  expectRejected(replaced(kValid, "size: [1.0, 0.2]", "size: [-1.0, 0.2]"), {"bad.yaml:5:", "positive"});
}
TEST(MapFile, RejectsGoalInsideObstacle) {
  expectRejected(replaced(kValid, "position: [2.0, 3.5]", "position: [2.0, 2.0]"), {"bad.yaml:8:", "goal", "inside an obstacle"});
}
TEST(MapFile, RejectsGoalOutsideBounds) {
  expectRejected(replaced(kValid, "position: [2.0, 3.5]", "position: [5.0, 3.5]"), {"goal", "outside the bounds"});
}
TEST(MapFile, RejectsStartRegionInsideObstacle) {
  expectRejected(replaced(kValid, "y: [0.5, 1.0]", "y: [1.8, 2.2]"), {"bad.yaml:10:", "start region", "inside an obstacle"});
}
TEST(MapFile, RejectsStartRegionOutsideBounds) {
  expectRejected(replaced(kValid, "x: [1.0, 3.0]", "x: [1.0, 6.0]"), {"start region", "outside the bounds"});
}
TEST(MapFile, RejectsGateOutOfBounds) {
  expectRejected(replaced(kValid, "to: [3.0, 3.0]", "to: [9.0, 3.0]"), {"bad.yaml:7:", "gate 0", "outside the bounds"});
}
TEST(MapFile, RejectsBadRangeAndShape) {
  expectRejected(replaced(kValid, "yaw: [0.0, 1.0]", "yaw: [1.0, 0.0]"), {"low <= high"});
  expectRejected(replaced(kValid, "center: [2.0, 2.0]", "center: [2.0]"), {"two numbers"});
  expectRejected("- just a list\n", {"not a map file"});
}

TEST(MapGenerator, SameSeedSameMapOtherSeedOtherMap) {
  EXPECT_EQ(mapToYaml(generalizationMap(5)), mapToYaml(generalizationMap(5)));
  EXPECT_NE(mapToYaml(generalizationMap(5)), mapToYaml(generalizationMap(6)));
}

TEST(MapGenerator, GeneralizationMapsRespectTheMargins) {
  for (uint64_t seed = 0; seed < 500; ++seed) {
    std::mt19937_64 rng(seed);
    const RoomParams p = sampleGeneralizationRoom(rng);
    ASSERT_GE(p.wall_y_m, 3.0);
    ASSERT_LE(p.wall_y_m, 5.0);
    ASSERT_GE(p.gap_center_x_m - 1.0, 0.5 - 1e-12);
    ASSERT_LE(p.gap_center_x_m + 1.0, 7.5 + 1e-12);
    ASSERT_GE(p.door_center_y_m - 0.5, p.wall_y_m + 0.05 + 0.5 - 1e-12);
    ASSERT_LE(p.door_center_y_m + 0.5, 7.5 + 1e-12);
    EXPECT_NO_THROW(validateMap(buildRoom(p), "gen"));
  }
}

TEST(MapGenerator, RandomisationStrengthZeroIsTheFixedLayout) {
  std::mt19937_64 rng(3);
  const RoomParams p = sampleRandomisedRoom(rng, 0.0, 2.5, 1.5);
  EXPECT_DOUBLE_EQ(p.wall_y_m, 4.0);
  EXPECT_DOUBLE_EQ(p.gap_center_x_m, 4.0);
  EXPECT_DOUBLE_EQ(p.door_center_y_m, 6.0);
  EXPECT_THROW(fixedRoom("impossible"), std::invalid_argument);
}

}  // namespace
}  // namespace fb
