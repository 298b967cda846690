// Planning benchmarks: one Reeds-Shepp RRT* plan of 1,000 iterations on the hard room from the
// starts of the first episodes, with the motion check that computes each motion's Reeds-Shepp
// path once ("path", the default) and OMPL's default check that solves it again for every state
// ("discrete", the old path). Both check the same states, so both return the same plans; the
// ratio of their times is the speed-up of the motion check.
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

void BM_PlanHard(benchmark::State& state, bool fast, bool follower_aware) {
  const fb::Map hard = fb::buildRoom(fb::fixedRoom("hard"));
  const std::vector<fb::Pose2> starts = hardStarts(hard, 8);
  fb::PlannerSettings s;
  s.fast_reeds_shepp = fast;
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
BENCHMARK_CAPTURE(BM_PlanHard, fast, true, false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, ompl_default, false, false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, fast_follower_aware, true, true)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_PlanHard, ompl_default_follower_aware, false, true)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
