#!/usr/bin/env bash
# The several-followers results of docs/formations.md (SPEC section 11): every leader on the suite
# with a chain of 2, 3 and 4 followers (300 episodes each), then success against the number of
# followers beside the committed one-follower runs (data/results/shield-every-leader, 600 episodes).
# Run from the repository root after `make build`; writes into OUT (default results/followers).
set -euo pipefail
bin=${BIN:-build/bin}
out=${1:-results/followers}
leaders=network,shipped,apf-path,apf-path:shield=1,recover=1,ompl-predict
for n in 2 3 4; do
  "$bin/compare" --controllers "$leaders" --maps suite --episodes 300 --followers "$n" --formation chain \
    --out "$out/chain-$n" --quiet
done
"$bin/plot_runs" --against followers --maps suite --out "$out/success_vs_followers" \
  --title "success against followers in a chain - suite (1: 600 episodes, 2-4: 300)" \
  --only network --only shipped --only apf-path --only apf-path:shield=1,recover=1 --only ompl-predict \
  data/results/shield-every-leader "$out"/chain-2 "$out"/chain-3 "$out"/chain-4
