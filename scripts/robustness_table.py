#!/usr/bin/env python3
"""Prints the robustness table of docs/robustness.md (every leader on the scenario suite under the
nominal, realistic and harsh condition sets) from the committed runs' summary.json files; the
test cli.readme_blocks checks that docs/robustness.md holds exactly these lines. After rerunning
the runs (scripts/robustness.sh), paste this script's output over the table.

Usage: scripts/robustness_table.py [RESULTS_DIR]   (default data/results/robustness)
"""
import json
import os
import sys

CONDITIONS = ('nominal', 'realistic', 'harsh')
LEADERS = [
    ('`shipped`', 'shipped'),
    ('`shipped-robust`', 'shipped-robust'),
    ('`leader_realistic.pt` behind the shield', 'dqn:model=data/models/leader_realistic.pt,shield=1,recover=1'),
    ('`network`', 'network'),
    ('`ompl-predict`', 'ompl-predict'),
    ('`apf-path`', 'apf-path'),
    ('`ompl`', 'ompl'),
    ('`apf`', 'apf'),
]
BEST = 'shipped-robust'


def pct(x):
    return f'{100 * x:.1f}'


def cell(summary, label):
    run = next(r for r in summary['runs'] if r['label'] == label)
    lo, hi = run['success_rate_ci95']
    text = f'{pct(run["success_rate"])} [{pct(lo)}, {pct(hi)}]'
    if label != BEST:  # paired with the best on the same episodes: its wins / this leader's, McNemar p
        p = next(p for p in summary['paired'] if {p['a'], p['b']} == {label, BEST})
        best_only, other_only = (p['a_only'], p['b_only']) if p['a'] == BEST else (p['b_only'], p['a_only'])
        text += f' ({best_only} / {other_only}, p = {p["mcnemar_p"]:.1g})'
    return text


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else 'data/results/robustness'
    summaries = {c: json.load(open(os.path.join(root, c, 'summary.json'))) for c in CONDITIONS}
    print('| leader | ' + ' | '.join(f'`{c}`' for c in CONDITIONS) + ' |')
    print('| --- | ' + ' | '.join('---' for _ in CONDITIONS) + ' |')
    for name, label in LEADERS:
        print(f'| {name} | ' + ' | '.join(cell(summaries[c], label) for c in CONDITIONS) + ' |')


if __name__ == '__main__':
    main()
