// Planning benchmarks: one Reeds-Shepp RRT* plan of 1,000 iterations on the hard room from the
// starts of the first 8 episodes in turn, with each PlannerSettings::rs_solver: "fast" (the
// default), "exact" (the same plans as OMPL's defaults) and "ompl" (OMPL's defaults, the path
// before them). The ratio of ompl's time to fast's is the planner's speed-up.
#include <benchmark/benchmark.h>

#include <vector>

#include "planners/reeds_shepp_planner.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"

namespace {

std::vector<fb::Pose2> hardStarts(const fb::Map& map, int n) {
  fb::FormationEnv env(fb::EnvSettings{});
  std::vector<fb::Pose2> starts;
  for (int i = 0; i < n; ++i) {
    env.reset(map, static_cast<uint64_t>(i + 1));
    starts.push_back(env.leader());
  }
  return starts;
}

void BM_PlanHard(benchmark::State& state, const char* solver, bool follower_aware) {
  const fb::Map hard = fb::buildRoom(fb::fixedRoom("hard"));
  const std::vector<fb::Pose2> starts = hardStarts(hard, 8);
  fb::PlannerSettings s;
  s.rs_solver = solver;
  s.follower_aware = follower_aware;
  fb::ReedsSheppPlanner planner(hard, s);
  size_t i = 0, solved = 0;
  for (auto _ : state) {
    const fb::PlanResult r = planner.plan(starts[i % starts.size()], static_cast<uint32_t>(i + 1));
    solved += r.solved;
    ++i;
    benchmark::DoNotOptimize(r.length_m);
  }
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(i);
}
BENCHMARK_CAPTURE(BM_PlanHard, fast, "fast", false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, exact, "exact", false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, ompl, "ompl", false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, fast_follower_aware, "fast", true)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, ompl_follower_aware, "ompl", true)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
