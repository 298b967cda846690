// Difficulty descriptors checked by hand on simple maps, and the suite generator over 1,000 seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "world/descriptors.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace fb {
namespace {

/// An empty room [0, L] x [0, W] whose long walls are boxes (bounds a little wider), start at
/// x = 0.5, goal at x = L - 0.5 on the centre line, no gates.
Map corridor(double length, double width) {
  Map m;
  m.name = "corridor";
  m.bounds_min = {-1, -1}, m.bounds_max = {length + 1, width + 1};
  m.obstacles = {{{0.5 * length, -0.05}, {length, 0.1}, 0.0},
                 {{0.5 * length, width + 0.05}, {length, 0.1}, 0.0},
                 {{-0.05, 0.5 * width}, {0.1, width + 0.2}, 0.0},
                 {{length + 0.05, 0.5 * width}, {0.1, width + 0.2}, 0.0}};
  m.start.x = {0.5, 0.5}, m.start.y = {0.5 * width, 0.5 * width}, m.start.yaw = {0, 0};
  m.goal = {{length - 0.5, 0.5 * width}, 0.3};
  return m;
}

TEST(Descriptors, StraightCorridorHasItsWidthAsCharacteristicDimensionAndTortuosityOne) {
  for (double width : {1.2, 2.0}) {
    const MapDescriptors d = describeMap(corridor(10.0, width));
    EXPECT_NEAR(d.characteristic_dimension_m, width, 1e-9) << width;
    EXPECT_NEAR(d.narrowest_passage_m, width, 1e-9) << width;
    EXPECT_NEAR(d.tortuosity, 1.0, 1e-9) << width;
    EXPECT_NEAR(d.path_length_m, 9.0, 1e-9) << width;
    EXPECT_NEAR(d.turning_rad, 0.0, 1e-9) << width;
    EXPECT_EQ(d.gates, 0);
    // Along the centre line the closest wall is the long one (width / 2), except near the ends.
    EXPECT_LT(d.closest_obstacle_m, 0.5 * width + 1e-9);
    EXPECT_GT(d.closest_obstacle_m, 0.5 * width - 0.05);
  }
}

TEST(Descriptors, OneBoxAtAKnownDistanceFromThePath) {
  Map m;
  m.name = "box";
  m.bounds_min = {0, 0}, m.bounds_max = {20, 20};
  m.obstacles = {{{10, 12}, {1, 1}, 0.0}};  // lower face 1.5 m above the straight path y = 10
  m.start.x = {2, 2}, m.start.y = {10, 10}, m.start.yaw = {0, 0};
  m.goal = {{18, 10}, 0.3};
  const ReferencePath p = referencePath(m);
  ASSERT_EQ(p.points.size(), 2u);  // the box does not bend the shortest path
  EXPECT_NEAR(p.length_m, 16.0, 1e-9);
  const MapDescriptors d = describeMap(m, p);
  // Closest obstacle, integrated independently: min(distance to the box, to the bounds).
  double sum = 0;
  const int n = 1600;
  for (int i = 0; i <= n; ++i) {
    const Vec2 q{2.0 + 16.0 * i / n, 10.0};
    sum += std::min({boxSignedDistance(m.obstacles[0], q), q.x(), 20.0 - q.x(), 10.0});
  }
  EXPECT_NEAR(d.closest_obstacle_m, sum / (n + 1), 0.01);
  // Narrowest passage: at x = 10 the ray up meets the box at 1.5 m, the ray down reaches the
  // 5 m cap; every other direction sees farther.
  EXPECT_NEAR(d.narrowest_passage_m, 6.5, 1e-9);
  EXPECT_NEAR(d.tortuosity, 1.0, 1e-12);
}

TEST(Descriptors, HardMapPassesTheGapThenTheDoor) {
  const Map hard = buildRoom(fixedRoom("hard"));
  const ReferencePath p = referencePath(hard);
  ASSERT_EQ(p.gate_crossings.size(), 2u);
  EXPECT_NEAR(p.gate_crossings[0].y(), 4.0, 1e-9);
  EXPECT_GE(p.gate_crossings[0].x(), 3.25 - 1e-9);  // inside the gap, 0.25 m from its posts
  EXPECT_LE(p.gate_crossings[0].x(), 4.75 + 1e-9);
  EXPECT_NEAR(p.gate_crossings[1].x(), 8.0, 1e-9);
  const MapDescriptors d = describeMap(hard, p);
  EXPECT_EQ(d.gates, 2);
  EXPECT_NEAR(d.narrowest_passage_m, 1.0, 0.01);  // the door
  // Start (4, 1.5), through the gap, round the lower door post (8, 5.5) with 0.25 m, to (8.7, 6).
  EXPECT_GT(d.path_length_m, (hard.goal.position - Vec2(4, 1.5)).norm());
  EXPECT_LT(d.path_length_m, 8.5);
  EXPECT_GT(d.turning_rad, 0.5);
}

TEST(Descriptors, GateOrderChangesThePath) {
  Map hard = buildRoom(fixedRoom("hard"));
  const double forward = referencePath(hard).length_m;
  std::swap(hard.gates[0], hard.gates[1]);  // the door first: out through the door, back, gap, out again
  hard.goal.position = {4.0, 5.0};          // above the gap, so the order is possible
  const ReferencePath p = referencePath(hard);
  ASSERT_EQ(p.gate_crossings.size(), 2u);
  EXPECT_NEAR(p.gate_crossings[0].x(), 8.0, 1e-9);
  EXPECT_GT(p.length_m, forward);
}

TEST(Descriptors, MapWithoutReferencePathSaysSo) {
  Map hard = buildRoom(fixedRoom("hard"));
  hard.obstacles.push_back({{4.0, 4.0}, {2.2, 0.1}, 0.0});  // closes the gap
  try {
    describeMap(hard);
    FAIL() << "expected NoReferencePath";
  } catch (const NoReferencePath& e) {
    EXPECT_NE(std::string(e.what()).find("gate 'gap'"), std::string::npos) << e.what();
  }
}

TEST(Descriptors, BarnScore) {
  EXPECT_DOUBLE_EQ(barnScore(false, 10, 10), 0.0);
  EXPECT_DOUBLE_EQ(barnScore(true, 10, 10), 0.5);   // faster than 2 T_ref counts as 2 T_ref
  EXPECT_DOUBLE_EQ(barnScore(true, 40, 10), 0.25);
  EXPECT_DOUBLE_EQ(barnScore(true, 500, 10), 0.125);  // slower than 8 T_ref counts as 8 T_ref
}

TEST(Descriptors, DifficultyBinsAreOrdered) {
  const auto& e = difficultyEdges();
  for (size_t k = 1; k < e.size(); ++k) EXPECT_LT(e[k - 1], e[k]);
  EXPECT_EQ(difficultyBin(e.front() - 1.0), 0);
  EXPECT_EQ(difficultyBin(e.back() + 1.0), kDifficultyBins - 1);
  EXPECT_EQ(difficultyBinLabel(0), "1 (easiest)");
}

/// The committed suite's index: the normalisation and the bin edges come from it.
TEST(Descriptors, NormalisationMatchesTheCommittedSuite) {
  std::ifstream in(std::string(std::getenv("FB_DATA_DIR") ? std::getenv("FB_DATA_DIR") : "data") + "/maps/suite/index.csv");
  ASSERT_TRUE(in) << "data/maps/suite/index.csv missing";
  std::string line;
  std::getline(in, line);
  std::vector<std::array<double, 10>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::array<double, 10> r{};
    for (int c = 0; c < 13 && std::getline(ss, cell, ','); ++c)
      if (c >= 3) r[c - 3] = std::stod(cell);
    rows.push_back(r);
  }
  ASSERT_EQ(rows.size(), 300u);
  const auto& norm = difficultyNorm();
  for (int k = 0; k < 9; ++k) {
    double mean = 0, var = 0;
    for (const auto& r : rows) mean += r[k];
    mean /= rows.size();
    for (const auto& r : rows) var += (r[k] - mean) * (r[k] - mean);
    const double sd = std::sqrt(var / rows.size());
    EXPECT_NEAR(norm[k].mean, mean, 1e-3 * std::max(1.0, std::abs(mean))) << descriptorNames()[k];
    EXPECT_NEAR(norm[k].std, sd, 1e-3 * std::max(1.0, sd)) << descriptorNames()[k];
  }
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_LE(rows[i - 1][9], rows[i][9]) << "index not ordered by difficulty";
  // Each bin holds a fifth of the suite.
  std::array<int, kDifficultyBins> counts{};
  for (const auto& r : rows) ++counts[difficultyBin(r[9])];
  for (int c : counts) EXPECT_NEAR(c, 60, 1);
}

TEST(SuiteGenerator, ThousandSeedsFeasibleLoadableAndCoveringEveryFeature) {
  std::vector<SuiteFeatures> features;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    const SuiteRoom room = suiteRoom(seed);
    const Map loaded = parseMap(mapToYaml(room.map), room.map.name);  // throws if not loadable
    ReferencePath path;
    ASSERT_EQ(feasibleSuiteRoom(loaded, &path), "") << room.map.name;
    const Vec2 size = room.map.bounds_max - room.map.bounds_min;
    EXPECT_GE(std::min(size.x(), size.y()), 6.0) << room.map.name;
    EXPECT_LE(std::max(size.x(), size.y()), 14.0 + 1.5 + 1e-9) << room.map.name;
    EXPECT_EQ(room.map.gates.size(), static_cast<size_t>(room.features.inner_walls + 1));
    features.push_back(room.features);
  }
  std::cout << "feature shares over 1,000 suite seeds:\n";
  for (const auto& [name, share] : featureShares(features)) {
    std::cout << "  " << name << ": " << 100.0 * share << "%\n";
    EXPECT_GT(share, 0.0) << name << " never occurs";
  }
}

TEST(SuiteGenerator, SameSeedSameRoomOtherSeedOtherRoom) {
  EXPECT_EQ(mapToYaml(suiteMap(42)), mapToYaml(suiteMap(42)));
  EXPECT_NE(mapToYaml(suiteMap(42)), mapToYaml(suiteMap(43)));
  EXPECT_EQ(suiteMap(42).name, "suite-00042");
}

TEST(SuiteGenerator, TrainingSeedsAreNeverTestSeeds) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) EXPECT_GE(trainingSuiteSeed(rng), uint64_t{1} << 63);
}

}  // namespace
}  // namespace fb
