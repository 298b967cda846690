// World benchmarks: one leader decision of FormationEnv on the hard map (4 physics steps, the
// follower, collision checks, the 21-ray scan, the reward), and the raw queries per backend.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "world/descriptors.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"
#include "world/suite_generator.hpp"

namespace {

/// Leader decisions of a world of settings `s` on the hard map, a random turn each, a new episode
/// after each end (timed with the decisions unless `untimed_resets`).
void stepHard(benchmark::State& state, const fb::EnvSettings& s, bool untimed_resets = false) {
  fb::FormationEnv env(s);
  const fb::Map hard = fb::buildRoom(fb::fixedRoom("hard"));
  uint64_t seed = 1;
  env.reset(hard, seed);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> w(-1.0, 1.0);
  for (auto _ : state) {
    const fb::StepResult r = env.step({0.3, w(rng)});
    benchmark::DoNotOptimize(r.reward);
    if (!r.terminated && !r.truncated) continue;
    if (untimed_resets) state.PauseTiming();
    env.reset(hard, ++seed);
    if (untimed_resets) state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EnvStep(benchmark::State& state, const char* backend) {
  fb::EnvSettings s;
  s.collision_backend = backend;
  stepHard(state, s);
}
BENCHMARK_CAPTURE(BM_EnvStep, bullet, "bullet");
BENCHMARK_CAPTURE(BM_EnvStep, fcl, "fcl");

/// One decision with range(0) followers in a chain (range(1) 0) or a wedge (1): the cost a
/// formation adds to a step (SPEC section 11). Resets are not timed: with more followers and
/// random turns episodes end within a few decisions, and a fair start of four followers
/// simulates the whole formation for each candidate start.
void BM_EnvStepFollowers(benchmark::State& state) {
  fb::EnvSettings s;
  s.formation.followers = static_cast<int>(state.range(0));
  s.formation.shape = state.range(1) ? fb::FormationShape::kWedge : fb::FormationShape::kChain;
  stepHard(state, s, true);
}
BENCHMARK(BM_EnvStepFollowers)->ArgsProduct({{1, 2, 3, 4}, {0, 1}})->ArgNames({"followers", "wedge"});

void BM_Scan21(benchmark::State& state, const char* backend) {
  const fb::Map hard = fb::buildRoom(fb::fixedRoom("hard"));
  auto world = fb::makeCollisionWorld(backend, hard.obstacles);
  std::vector<double> angles(21), out(21);
  for (int i = 0; i < 21; ++i) angles[i] = -M_PI / 3 + i * (2 * M_PI / 3) / 20;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.3, 7.7), a(-M_PI, M_PI);
  for (auto _ : state) {
    world->scan({u(rng), u(rng)}, a(rng), angles, 3.0, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_Scan21, bullet, "bullet");
BENCHMARK_CAPTURE(BM_Scan21, fcl, "fcl");

void BM_Clearance(benchmark::State& state, const char* backend) {
  const fb::Map hard = fb::buildRoom(fb::fixedRoom("hard"));
  auto world = fb::makeCollisionWorld(backend, hard.obstacles);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.3, 7.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(world->clearance({{u(rng), u(rng)}, 0.15}, 1.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_Clearance, bullet, "bullet");
BENCHMARK_CAPTURE(BM_Clearance, fcl, "fcl");

}  // namespace

// Describing a map (reference path and descriptors, SPEC section 8): target <= 50 ms. The hard
// room, and the committed suite's room of the longest reference path (suite-00149, 17.3 m).
void BM_DescribeMap(benchmark::State& state, const char* which) {
  const fb::Map map = std::string(which) == "hard" ? fb::buildRoom(fb::fixedRoom("hard")) : fb::suiteMap(149);
  for (auto _ : state) benchmark::DoNotOptimize(fb::describeMap(map).difficulty);
}
BENCHMARK_CAPTURE(BM_DescribeMap, hard, "hard")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DescribeMap, suite, "suite")->Unit(benchmark::kMillisecond);

// One suite room drawn until feasible and described, as make_maps writes it: 300 rooms <= 60 s.
void BM_SuiteRoom(benchmark::State& state) {
  uint64_t seed = 1;
  for (auto _ : state) {
    const fb::SuiteRoom room = fb::suiteRoom(seed++);
    benchmark::DoNotOptimize(fb::describeMap(room.map, room.path).difficulty);
  }
}
BENCHMARK(BM_SuiteRoom)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
