#!/usr/bin/env python3
"""Prints the README's headline table (every leader on the scenario suite) from the committed
compare runs' summary.json files, so that the table is the data's: the test cli.readme_blocks
checks that README.md holds exactly these lines. After rerunning the runs
(scripts/readme_results.sh), paste this script's output over the table.

Usage: scripts/headline.py [RESULTS_DIR]   (default data/results)
"""
import json
import os
import sys

# (what the row calls the leader, run folder, the leader's label in that run)
ROWS = [
    ('`shipped`: `leader.pt` behind its shield', 'shipped/presets-suite', 'shipped'),
    ('`network`: the same network alone', 'shipped/presets-suite', 'network'),
    ('`ompl-predict`: the follower-predicting planner', 'suite-predict', 'ompl:predict=1'),
    ('`apf-path`: APF on path guidance', 'suite-apf-path', 'apf:path=1,lookahead=0.8,path_margin=0.25'),
    ('APF toward the next gate', 'suite-apf', 'apf:waypoints=1'),
    ('OMPL Reeds-Shepp (RRT*)', 'suite', 'ompl'),
    ('OMPL, follower-aware target', 'suite', 'ompl:follower_aware=1'),
    ("APF toward the goal (the paper's baseline)", 'suite-apf', 'apf'),
    ("`paper`: the paper's full system (`leader_per.pt`)", 'suite', 'dqn:model=data/models/leader_per.pt'),
]


def pct(x):
    return f'{100 * x:.1f}'


def row(name, folder, label, root):
    runs = json.load(open(os.path.join(root, folder, 'summary.json')))['runs']
    run = next(r for r in runs if r['label'] == label)
    lo, hi = run['success_rate_ci95']
    bins = {b['bin']: b['success_rate'] for b in run['by_difficulty']}
    rate = pct(run['success_rate'])
    rate = f'**{rate}**' if label == 'shipped' else rate
    return (f'| {name} | {rate} [{pct(lo)}, {pct(hi)}] | {pct(bins[1])} | {pct(bins[3])} | {pct(bins[5])} | '
            f'`--controllers {label}` |')


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else 'data/results'
    print('| leader | success % [95% CI] | bin 1 (easiest) | bin 3 | bin 5 (hardest) | command '
          '(`build/bin/compare ... --maps suite --episodes 600`) |')
    print('| --- | --- | --- | --- | --- | --- |')
    for name, folder, label in ROWS:
        print(row(name, folder, label, root))


if __name__ == '__main__':
    main()
