#!/usr/bin/env bash
# The robustness results of docs/results.md#robustness (SPEC section 10): every leader on the
# suite under the nominal, realistic and harsh condition sets (600 episodes each), and against the
# follower's true delay with leaders assuming 4 (600 episodes per delay). About 45 minutes on 2
# cores. Run from the repository root after `make build`; writes into OUT (default results/robustness).
set -euo pipefail
bin=${BIN:-build/bin}
out=${1:-results/robustness}
leaders=network,shipped,shipped-robust,dqn:model=data/models/leader_realistic.pt,shield=1,recover=1,apf-path,ompl-predict,apf,ompl
for c in nominal realistic harsh; do
  "$bin/compare" --controllers "$leaders" --maps suite --episodes 600 --conditions "$c" --out "$out/$c" --quiet
done
"$bin/compare" --controllers network,shipped,shipped-robust,apf-path,ompl-predict --maps suite --episodes 600 \
  --delays 0,2,4,6,8 --out "$out/delays" --quiet
