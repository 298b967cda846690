// Planning benchmarks: one Reeds-Shepp RRT* plan of 1,000 iterations on the hard room from each of
// the starts of the first 8 episodes once, with the same seeds, for each PlannerSettings::rs_solver:
// "fast" (the default), "exact" (the same plans as OMPL's defaults) and "ompl" (OMPL's defaults,
// the path before them). Every solver times the same 8 plans (a fixed iteration count: with a
// minimum time, the slow solver would time the first starts only), so the ratio of ompl's time
// to fast's is the planner's speed-up over one set of plans; `solved` counts the plans solved.
#include <benchmark/benchmark.h>

#include <vector>

#include "planners/reeds_shepp_planner.hpp"
#include "world/formation_env.hpp"
#include "world/map_generator.hpp"

namespace {

constexpr int kPlans = 8;  ///< plans per solver: each start once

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
  const std::vector<fb::Pose2> starts = hardStarts(hard, kPlans);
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
  state.counters["solved"] = static_cast<double>(solved);
}
BENCHMARK_CAPTURE(BM_PlanHard, fast, "fast", false)->Unit(benchmark::kMillisecond)->Iterations(kPlans);
BENCHMARK_CAPTURE(BM_PlanHard, exact, "exact", false)->Unit(benchmark::kMillisecond)->Iterations(kPlans);
BENCHMARK_CAPTURE(BM_PlanHard, ompl, "ompl", false)->Unit(benchmark::kMillisecond)->Iterations(kPlans);
BENCHMARK_CAPTURE(BM_PlanHard, fast_follower_aware, "fast", true)->Unit(benchmark::kMillisecond)->Iterations(kPlans);
BENCHMARK_CAPTURE(BM_PlanHard, ompl_follower_aware, "ompl", true)->Unit(benchmark::kMillisecond)->Iterations(kPlans);

}  // namespace

BENCHMARK_MAIN();
