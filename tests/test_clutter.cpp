// The dense-clutter family: seeded, feasible for the pair, its draws within their ranges, the
// committed test set what the generator makes, and its training half apart from it.
#include <gtest/gtest.h>

#include <filesystem>

#include "world/clutter_generator.hpp"
#include "world/descriptors.hpp"
#include "world/formation_env.hpp"
#include "world/suite_generator.hpp"

namespace fb {
namespace {

TEST(Clutter, SameSeedSameWorldOtherSeedOtherWorld) {
  EXPECT_EQ(mapToYaml(clutterMap(7)), mapToYaml(clutterMap(7)));
  EXPECT_NE(mapToYaml(clutterMap(7)), mapToYaml(clutterMap(8)));
  EXPECT_EQ(clutterMap(7).name, "clutter-00007");
}

TEST(Clutter, DrawsStayInTheirRanges) {
  for (uint64_t s = 1; s <= 50; ++s) {
    const ClutterParams p = drawClutterParams(s);
    EXPECT_GE(p.width_m, 4.5);
    EXPECT_LE(p.width_m, 6.0);
    EXPECT_GE(p.length_m, 10.5);
    EXPECT_LE(p.length_m, 12.0);
    EXPECT_GE(p.fill, 0.36);
    EXPECT_LE(p.fill, 0.46);
    EXPECT_GE(p.smoothing, 2);
    EXPECT_LE(p.smoothing, 4);
    EXPECT_GE(p.corridor_m, 0.7);
    EXPECT_LE(p.corridor_m, 1.0);
  }
}

TEST(Clutter, EveryWorldIsFeasibleForThePairAndCluttered) {
  for (uint64_t s = 100; s < 120; ++s) {
    const Map m = clutterMap(s);
    ReferencePath path;
    EXPECT_EQ(feasibleSuiteRoom(m, &path), "") << m.name;
    EXPECT_GE(m.obstacles.size(), 10u) << m.name;
    EXPECT_GT((m.goal.position - Vec2(m.start.x[0], m.start.y[0])).norm(), 8.0) << m.name;
    const MapDescriptors d = describeMap(m);
    EXPECT_GE(d.narrowest_passage_m, 0.5) << m.name;  // the pair's disc with its margin passes
  }
}

TEST(Clutter, DenserDrawsFillMore) {
  ClutterParams sparse = drawClutterParams(3), dense = sparse;
  sparse.fill = 0.36, dense.fill = 0.46;
  auto area = [](const Map& m) {
    double a = 0;
    for (const Box& b : m.obstacles) a += b.size.x() * b.size.y();
    return a;
  };
  EXPECT_LT(area(buildClutter(sparse, 5)), area(buildClutter(dense, 5)));
}

TEST(Clutter, TheCommittedTestSetIsTheGenerators) {
  namespace fs = std::filesystem;
  for (uint64_t s : {1, 150, 300}) {
    const Map m = clutterMap(s);
    const fs::path file = fs::path("data/maps/clutter") / (m.name + ".yaml");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(mapToYaml(loadMap(file)), mapToYaml(parseMap(mapToYaml(m), "generated"))) << file;
  }
}

TEST(Clutter, TrainingWorldsAreNotTestWorlds) {
  std::mt19937_64 rng(1);
  const uint64_t s = trainingSuiteSeed(rng);
  EXPECT_GE(s, uint64_t{1} << 63);
  EXPECT_NE(clutterMap(s).name.substr(0, 8), "clutter-0");  // its name carries the high seed
}

}  // namespace
}  // namespace fb
