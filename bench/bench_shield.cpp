// The follower shield's decision: one decision of the shipped leader (data/models/leader.pt)
// driving the suite's rooms, behind the shipped shield (shield=1,recover=1), behind the former
// shipped setting's structure (the paced wait, a berth window of four, margin_lag and hurry:
// the old path, with berth_rank in place of the removed berth_q) and alone, in the same run.
// Episodes start again as they end; each decision is timed, the episode starts are not. Part of
// bench_learning (its main configures the runtime).
#include <benchmark/benchmark.h>

#include <memory>

#include "learning/dqn_controller.hpp"
#include "shield/follower_shield.hpp"
#include "world/formation_env.hpp"
#include "world/map.hpp"
#include "world/seeding.hpp"

namespace {

fb::ShieldSettings setting(int which) {
  fb::ShieldSettings s;
  s.on = which < 2;
  s.recovery.on = true;
  if (which == 1) {
    s.wait_m = 0.5, s.wait_speed_mps = 0.31, s.pace = true;
    s.berth_rank = 4, s.berth_m = 0.25, s.berth_pair = true, s.margin_lag_m = 0.1, s.hurry = 0.5;
  }
  return s;
}

/// Arg 0: the shipped shield; 1: the former setting's structure; 2: the network alone.
/// range(1): followers in a chain (1: the paper's pair).
void BM_ShieldedDecision(benchmark::State& state) {
  static const fb::LoadedModel model = fb::loadModel("data/models/leader.pt");
  fb::ShieldedController c(std::make_unique<fb::DqnController>(model), setting(static_cast<int>(state.range(0))), "dqn");
  fb::EnvSettings es;
  es.sensing = model.info.sensing;
  es.formation.followers = static_cast<int>(state.range(1));
  fb::FormationEnv env(es);
  int episode = 0;
  auto start = [&] {
    char name[64];
    std::snprintf(name, sizeof name, "data/maps/suite/suite-%05d.yaml", 1 + episode % 300);
    env.reset(fb::loadMap(name), fb::episodeSeed(1, episode));
    fb::startEpisode(c, env, fb::episodeSeed(1, episode));
    ++episode;
  };
  start();
  for (auto _ : state) {
    const fb::StepResult r = env.step(c.command(env.view()).command);
    if (r.terminated || r.truncated) {
      state.PauseTiming();
      start();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ShieldedDecision)
    ->Args({0, 1})->Args({1, 1})->Args({2, 1})->Args({0, 2})->Args({0, 3})->Args({0, 4})
    ->ArgNames({"setting", "followers"})->Unit(benchmark::kMicrosecond)->MinTime(5.0);

}  // namespace
