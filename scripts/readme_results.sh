#!/usr/bin/env bash
# Regenerates every figure the README and docs/ quote, into results/ (about 90 minutes on 2 cores).
# Run from the repository root after `make build`. A few study runs need networks the tree does
# not keep (their training commands are in docs/notebook/): `needs` skips those runs, naming the
# missing file, unless it has been remade.
set -euo pipefail
bin=build/bin
out=${1:-results}
needs() { for f; do [ -f "$f" ] || { echo "skipped: $f is not kept; remake it first" >&2; return 1; }; done; }
# The shipped leader (data/models/leader.pt) alone and behind its shield as it is meant to run,
# on the suite, the fixed, generalization and varied maps and the extra rooms; its second seed;
# leader_suite.pt behind the shield under its own label (about 12 minutes).
W=dqn:shield=1,recover=1,wait=0.5,wait_speed=0.31,pace=1
$bin/compare --controllers dqn,dqn:shield=1,recover=1,$W,$W,rim_margin=0.15,margin_lag=0.1 --maps suite --episodes 600 --out "$out/shipped/suite"
$bin/compare --controllers dqn,$W --maps easy,medium,hard,generalization,varied --episodes 500 --out "$out/shipped/maps"
$bin/compare --controllers dqn,$W --maps data/maps/extra --episodes 100 --out "$out/shipped/extra"
S2=data/models/speed/v045-follower-sensing-seed-2/leader.pt
$bin/compare --controllers dqn:model=$S2,${W#dqn:} --maps suite --episodes 600 --out "$out/shipped/seed-2/suite"
$bin/compare --controllers dqn:model=$S2,${W#dqn:} --maps hard,generalization --episodes 500 --out "$out/shipped/seed-2/maps"
$bin/compare --controllers dqn:model=data/models/leader_suite.pt,shield=1 --maps suite --episodes 600 --out "$out/shipped/previous"
# The presets `shipped` (leader.pt behind its shield with stall recovery) and `network` on the
# suite and on hard and generalization; every leader with and without the shield (about 8
# minutes). The earlier shipped setting's runs (shipped/berth/, shipped/hurry/) used the berth
# window in Q units (berth_q), since removed: they stay as its record.
$bin/compare --controllers shipped,network --maps suite --episodes 600 --out "$out/shipped/presets-suite"
$bin/compare --controllers shipped,network --maps hard,generalization --episodes 500 --out "$out/shipped/presets-maps"
$bin/compare --controllers shipped,network --maps data/maps/suite/suite-00009.yaml --episodes 1 --out "$out/shipped/figure"
$bin/compare --controllers network,shipped,apf-path,apf-path:shield=1,recover=1,ompl-predict,ompl-predict:shield=1,recover=1 \
  --maps suite --episodes 600 --out "$out/shield-every-leader"
# The suite leader shipped before the current one (leader_suite.pt) and its final network on the
# fixed maps, generalization and varied maps, on the extra rooms and on the suite.
$bin/compare --model data/models/leader_suite.pt --controllers dqn,dqn:model=data/models/leader_suite_last.pt --maps easy,medium,hard,generalization,varied --episodes 500 --out "$out/leader-suite/maps"
$bin/compare --model data/models/leader_suite.pt --controllers dqn --maps data/maps/extra --episodes 100 --out "$out/leader-suite/extra"
$bin/compare --model data/models/leader_suite.pt --controllers dqn,dqn:model=data/models/leader_suite_last.pt --maps suite --episodes 600 --out "$out/leader-suite/suite"
# The leader shipped before it (varied layouts).
$bin/compare --controllers dqn --model data/models/leader_varied.pt --maps easy,medium,hard,generalization,varied --episodes 500 --out "$out/dqn"
$bin/compare --controllers dqn --model data/models/leader_varied_last.pt --maps easy,medium,hard,generalization,varied --episodes 500 --out "$out/dqn_last"
# The paper's full system, and the uniform-replay leader shipped before the varied curriculum.
$bin/compare --controllers dqn --model data/models/leader_per.pt --maps easy,medium,hard,generalization --episodes 500 --out "$out/dqn_per"
$bin/compare --controllers dqn --model data/models/ablations/no-per.pt --maps easy,medium,hard,generalization --episodes 500 --out "$out/no-per"
# All leaders on hard, same 500 episodes.
$bin/compare --controllers dqn:model=data/models/ablations/no-per.pt,apf,apf:waypoints=1,ompl,ompl:follower_aware=1 --maps hard --episodes 500 --out "$out/hard"
# The OMPL leader by itself (follower and pair collisions do not end episodes).
$bin/compare --controllers ompl,ompl:follower_aware=1 --maps hard --episodes 100 --leader-only --out "$out/ompl-leader-only"
# Maps outside the training families (data/maps/extra).
$bin/compare --controllers dqn:model=data/models/leader_varied.pt,dqn:model=data/models/ablations/no-per.pt,apf:waypoints=1,ompl --maps data/maps/extra --episodes 100 --out "$out/extra"
# Every leader on the scenario suite (data/maps/suite), the same 600 episodes (about 17 minutes).
$bin/compare --controllers apf,apf:waypoints=1,ompl,ompl:follower_aware=1,dqn:model=data/models/leader_varied.pt,dqn:model=data/models/leader_per.pt --maps suite --episodes 600 --out "$out/suite"
# APF on path guidance, tuned on rooms outside the suite, on the same suite episodes.
$bin/compare --controllers apf:path=1,lookahead=0.8,path_margin=0.25 --maps suite --episodes 600 --out "$out/suite-apf-path"
$bin/compare --controllers apf,apf:waypoints=1 --maps suite --episodes 600 --out "$out/suite-apf"
# The follower-predicting planner on the same suite episodes (about 25 minutes).
$bin/compare --controllers ompl,ompl:predict=1 --maps suite --episodes 600 --out "$out/suite-predict"
# leader_suite.pt behind its follower shield on the same suite episodes, and its rivals'
# figure (about 12 minutes); hard and generalization.
S=data/models/sensing
if needs $S/seed-1/leader.pt $S/seed-1/leader_last.pt $S/seed-2/leader.pt $S/seed-2/leader_last.pt; then
$bin/compare --model data/models/leader_suite.pt --controllers dqn,dqn:shield=1,dqn:model=$S/seed-1/leader.pt,dqn:model=$S/seed-1/leader_last.pt,dqn:model=$S/seed-2/leader.pt,dqn:model=$S/seed-2/leader_last.pt,dqn:model=$S/seed-1/leader.pt,shield=1,dqn:model=$S/seed-1/leader_last.pt,shield=1,dqn:model=$S/seed-2/leader.pt,shield=1,dqn:model=$S/seed-2/leader_last.pt,shield=1 --maps suite --episodes 600 --out "$out/suite-shield"
$bin/compare --model data/models/leader_suite.pt --controllers dqn:shield=1,wait=0.8,dqn:model=data/models/seeds/seed-2/leader.pt,shield=1,dqn:model=data/models/leader_per.pt,shield=1,dqn:model=data/models/leader_varied.pt,shield=1 --maps suite --episodes 600 --out "$out/suite-shield/more"
$bin/compare --model data/models/leader_suite.pt --controllers dqn:shield=1,wait=0.6 --maps suite --episodes 600 --out "$out/suite-shield/wait"
$bin/compare --model data/models/leader_suite.pt --controllers dqn,dqn:shield=1 --maps data/maps/extra --episodes 100 --out "$out/suite-shield/extra"
$bin/compare --model data/models/leader_suite.pt --controllers dqn,dqn:shield=1,dqn:shield=1,wait=0.6,dqn:model=$S/seed-1/leader_last.pt,shield=1,dqn:model=$S/seed-2/leader_last.pt,shield=1 --maps hard,generalization --episodes 500 --out "$out/suite-shield/maps"
else shield_runs=data/results/suite-shield  # the committed runs, drawn beside the new ones
fi
$bin/plot_runs --maps suite --out "$out/suite-all/success_vs_difficulty" --only dqn:shield=1 --only dqn --only ompl:predict=1 \
  --only apf:path=1,lookahead=0.8,path_margin=0.25 --only apf:waypoints=1 --only ompl --only ompl:follower_aware=1 --only apf \
  --only dqn:model=data/models/leader_varied.pt --only dqn:model=data/models/leader_per.pt \
  "${shield_runs:-$out/suite-shield}" "$out/suite-predict" "$out/suite-apf-path" "$out/suite"
# The Reeds-Shepp solvers, paired on hard (about 20 minutes).
$bin/compare --controllers ompl,ompl:rs_solver=exact,ompl:follower_aware=1,ompl:follower_aware=1,rs_solver=exact --maps hard --episodes 500 --out "$out/planning-speed"
# Ablation seeds 2 and 3 beside seed 1.
if needs data/models/seeds/seed-{2,3}/no-{per,dueling,stacking}.pt; then
$bin/compare --controllers dqn:model=data/models/ablations/no-per.pt,dqn:model=data/models/seeds/seed-2/no-per.pt,dqn:model=data/models/seeds/seed-3/no-per.pt,dqn:model=data/models/ablations/no-dueling.pt,dqn:model=data/models/seeds/seed-2/no-dueling.pt,dqn:model=data/models/seeds/seed-3/no-dueling.pt --maps hard,generalization --episodes 500 --out "$out/seeds-noper-nodueling"
$bin/compare --controllers dqn:model=data/models/ablations/no-stacking.pt,dqn:model=data/models/seeds/seed-2/no-stacking.pt,dqn:model=data/models/seeds/seed-3/no-stacking.pt --maps hard,generalization --episodes 500 --out "$out/seeds-nostacking"
fi
# Every leader under the condition sets, and against the follower's true delay (about 30 minutes).
BIN=$bin bash scripts/robustness.sh "$out/robustness"
# Speed.
$bin/bench_world --benchmark_min_time=1
$bin/bench_learning
$bin/bench_planning
