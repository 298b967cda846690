#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

/// Signed clearance of a point to the nearest obstacle of a map.
double clearanceOf(const Map& m, const Vec2& p) {
  double d = 1e9;
  for (const Box& b : m.obstacles) d = std::min(d, boxSignedDistance(b, p));
  return d;
}

/// The point that transformMap sends p to (an independent formula: rotation matrix, mirror).
Vec2 expectedImage(int symmetry, Vec2 p) {
  Vec2 d = p - Vec2{4.0, 4.0};
  if (symmetry >= 4) d.x() = -d.x();
  const double a = (symmetry % 4) * M_PI / 2;
  return Vec2{4.0, 4.0} + Vec2{std::cos(a) * d.x() - std::sin(a) * d.y(), std::sin(a) * d.x() + std::cos(a) * d.y()};
}

TEST(MapGenerator, TopWallDoor) {
  RoomParams p = fixedRoom("hard");
  p.door_wall = DoorWall::kTop;
  p.door_center_x_m = 2.5;
  const Map m = buildRoom(p);
  EXPECT_NO_THROW(validateMap(m, "top"));
  ASSERT_EQ(m.gates.size(), 2u);
  EXPECT_DOUBLE_EQ(m.gates[1].from.y(), 8.0);
  EXPECT_DOUBLE_EQ(m.gates[1].to.y(), 8.0);
  EXPECT_NEAR(m.gates[1].midpoint().x(), 2.5, 1e-12);
  EXPECT_NEAR((m.gates[1].to - m.gates[1].from).norm(), 1.0, 1e-12);
  EXPECT_NEAR(m.goal.position.x(), 2.5, 1e-12);
  EXPECT_NEAR(m.goal.position.y(), 8.7, 1e-12);
  EXPECT_GT(clearanceOf(m, {2.5, 8.0}), 0.45);  // the door is open
  EXPECT_LT(clearanceOf(m, {8.05, 6.0}), 0.0);  // and the right wall closed
  p.door_center_x_m = 0.3;
  EXPECT_THROW(buildRoom(p), std::invalid_argument);
}

TEST(MapGenerator, SymmetriesMoveEverythingTogether) {
  const Map hard = buildRoom(fixedRoom("hard"));
  EXPECT_EQ(mapToYaml(transformMap(hard, 0)), mapToYaml(hard));
  EXPECT_THROW(transformMap(hard, 8), std::invalid_argument);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> ux(-0.5, 9.5), uy(-0.5, 8.5);
  for (int s = 0; s < 8; ++s) {
    const Map t = transformMap(hard, s);
    EXPECT_NO_THROW(validateMap(t, "sym")) << s;
    EXPECT_EQ(t.obstacles.size(), hard.obstacles.size());
    for (size_t g = 0; g < hard.gates.size(); ++g) {
      EXPECT_NEAR((t.gates[g].from - expectedImage(s, hard.gates[g].from)).norm(), 0.0, 1e-12);
      EXPECT_NEAR((t.gates[g].to - expectedImage(s, hard.gates[g].to)).norm(), 0.0, 1e-12);
    }
    EXPECT_NEAR((t.goal.position - expectedImage(s, hard.goal.position)).norm(), 0.0, 1e-12);
    // Clearance is invariant: the image of a point is as far from the walls as the point.
    for (int i = 0; i < 500; ++i) {
      const Vec2 p{ux(rng), uy(rng)};
      ASSERT_NEAR(clearanceOf(t, expectedImage(s, p)), clearanceOf(hard, p), 1e-9) << s;
    }
    // The start headings turn with the room: the mid heading maps like a direction.
    const double mid = 0.5 * (hard.start.yaw[0] + hard.start.yaw[1]);
    const Vec2 dir = expectedImage(s, Vec2{4.0, 4.0} + Vec2{std::cos(mid), std::sin(mid)}) - Vec2{4.0, 4.0};
    const double tmid = 0.5 * (t.start.yaw[0] + t.start.yaw[1]);
    EXPECT_NEAR(std::abs(wrapAngle(tmid - std::atan2(dir.y(), dir.x()))), 0.0, 1e-9) << s;
    EXPECT_NEAR(t.start.yaw[1] - t.start.yaw[0], hard.start.yaw[1] - hard.start.yaw[0], 1e-12);
    EXPECT_GE(t.start.yaw[0], -M_PI);
    EXPECT_LT(t.start.yaw[0], M_PI);
  }
  // Four quarter turns are the identity; a quarter turn puts the door in the top wall.
  Map m = hard;
  for (int i = 0; i < 4; ++i) m = transformMap(m, 1);
  for (size_t i = 0; i < hard.obstacles.size(); ++i)
    EXPECT_NEAR((m.obstacles[i].center - hard.obstacles[i].center).norm(), 0.0, 1e-12);
  const Map q = transformMap(hard, 1);
  EXPECT_NEAR(q.gates[1].from.y(), 8.0, 1e-12);
  EXPECT_NEAR(q.goal.position.y(), 8.7, 1e-12);
}

TEST(MapGenerator, VariedMapsCoverEveryDoorWallAndStayValid) {
  EXPECT_EQ(mapToYaml(variedMap(9)), mapToYaml(variedMap(9)));
  EXPECT_NE(mapToYaml(variedMap(9)), mapToYaml(variedMap(10)));
  int left = 0, right = 0, top = 0, bottom = 0;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    const Map m = variedMap(seed);
    ASSERT_NO_THROW(validateMap(m, "varied"));
    const Vec2 g = m.goal.position;
    left += g.x() < 0.0, right += g.x() > 8.0, bottom += g.y() < 0.0, top += g.y() > 8.0;
    // The start region is always in the room, clear of the inner wall.
    const Vec2 c{0.5 * (m.start.x[0] + m.start.x[1]), 0.5 * (m.start.y[0] + m.start.y[1])};
    ASSERT_GT(clearanceOf(m, c), 0.4);
  }
  EXPECT_EQ(left + right + top + bottom, 400);
  for (int n : {left, right, top, bottom}) EXPECT_GT(n, 60);
  // Strength 0 is the plain randomised room, whatever the draw.
  std::mt19937_64 a(3), b(3);
  EXPECT_EQ(mapToYaml(sampleVariedRoom(a, 0.0, 2.5, 1.5)), mapToYaml(buildRoom(sampleRandomisedRoom(b, 0.0, 2.5, 1.5))));
}

}  // namespace
}  // namespace fb

namespace fb {
namespace {

// Inputs the fuzzer found (fuzz/regressions/map): each must be refused with a MapError, never
// another exception.
TEST(MapFile, FuzzRegressionsAreRefusedWithAMapError) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("fuzz/regressions/map")) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_THROW(parseMap(ss.str(), e.path().string()), MapError) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace fb
