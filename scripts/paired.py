#!/usr/bin/env python3
"""Paired comparison of leaders evaluated in separate compare runs.

compare pairs the controllers of one run episode by episode (the same start poses and maps).
Runs made separately with the same --maps, --episodes, --seed and --delays hold the same
episodes too; this joins their episodes.csv files on (maps, delay, episode), refuses episodes
whose seed or map differ, and prints each leader's success with its Wilson interval and, against
the reference leader, the discordant episodes and McNemar's exact p, and on the episodes both
succeed in the two leaders' mean follower minimum clearance and formation error (reference first),
as compare's paired output gives them.

Usage: scripts/paired.py --ref LABEL RUN_DIR_OR_CSV [...] [--label A --label B ...]
"""
import argparse
import csv
import gzip
import math
import os
import sys

from study_merge import mcnemar_p  # the study's exact McNemar test, one definition for both


def wilson(k, n, z=1.959964):
    if n == 0:
        return (0.0, 0.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def load(paths, labels):
    """{label: {(maps, delay, episode): (seed, map, success, follower clearance, formation error)}}
    from the runs' episodes.csv (or episodes.csv.gz, as committed runs keep them)."""
    out = {}
    for p in paths:
        f = os.path.join(p, "episodes.csv") if os.path.isdir(p) else p
        if not os.path.exists(f) and os.path.exists(f + ".gz"):
            f += ".gz"
        if not os.path.exists(f):
            raise SystemExit("paired: no episodes.csv at %s" % p)
        with (gzip.open(f, "rt") if f.endswith(".gz") else open(f)) as fh:
            for r in csv.DictReader(fh):
                if labels and r["label"] not in labels:
                    continue
                key = (r["maps"], r["delay"], int(r["episode"]))
                row = (r["seed"], r["map"], r["outcome"] == "success", float(r["follower_min_clear_m"]),
                       float(r["formation_err_mean_m"]))
                seen = out.setdefault(r["label"], {})
                if key in seen:  # the same leader in two runs must agree on the episode and its outcome;
                    # its clearance and formation error may differ in the last digits (a planner's
                    # floating-point path on another build), and the first run's are kept
                    if seen[key][:3] != row[:3]:
                        raise SystemExit("paired: %s gives episode %s two outcomes (%s)" % (r["label"], key, f))
                    continue
                seen[key] = row
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="compare output folders or episodes.csv files")
    ap.add_argument("--ref", required=True, help="the leader every other is paired with (its label)")
    ap.add_argument("--label", action="append", default=[],
                    help="a label to keep, as given to compare (repeat for several; default: all)")
    a = ap.parse_args()
    labels = list(a.label)  # labels hold commas (dqn:model=M,shield=1), so one flag per label
    if labels and a.ref not in labels:
        labels.append(a.ref)
    runs = load(a.runs, labels)
    if a.ref not in runs:
        raise SystemExit("paired: no leader labelled '%s' (have: %s)" % (a.ref, ", ".join(sorted(runs))))
    ref = runs[a.ref]
    print("%-50s %8s  %-16s %s" % ("leader", "success", "95% interval", "vs " + a.ref + ": ref won / leader won, McNemar p"))
    for label in [a.ref] + sorted(l for l in runs if l != a.ref):
        eps = runs[label]
        shared = sorted(set(eps) & set(ref))
        for k in shared:
            if eps[k][:2] != ref[k][:2]:
                raise SystemExit("paired: episode %s differs between %s and %s (seed or map): not the same episodes"
                                 % (k, label, a.ref))
        wins = sum(1 for k in eps if eps[k][2])
        lo, hi = wilson(wins, len(eps))
        cell = ""
        if label != a.ref:
            ref_only = sum(1 for k in shared if ref[k][2] and not eps[k][2])
            own_only = sum(1 for k in shared if eps[k][2] and not ref[k][2])
            cell = "%d / %d, p = %.2g (%d shared episodes)" % (ref_only, own_only, mcnemar_p(ref_only, own_only), len(shared))
            both = [k for k in shared if ref[k][2] and eps[k][2]]
            if both:
                mean = lambda run, col: sum(run[k][col] for k in both) / len(both)
                cell += "; both %d: clearance %.3f / %.3f m, formation error %.3f / %.3f m" % (
                    len(both), mean(ref, 3), mean(eps, 3), mean(ref, 4), mean(eps, 4))
        print("%-50s %7.1f%%  [%5.1f, %5.1f]   %s" % (label[:50], 100.0 * wins / max(1, len(eps)), 100 * lo, 100 * hi, cell))
    return 0


if __name__ == "__main__":
    sys.exit(main())
