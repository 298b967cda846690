#!/usr/bin/env python3
"""How steady a train_leader run's validation was: a Markdown table, one row per run.

For each run (a train_leader output folder, or a model's NAME.validation.csv) it reads
validation.csv and gives: the episode at which hard validation first reached --reach (95%), the
lowest hard validation at any later check (the stability criterion: a run that has learned the
task should not fall back), and the last check's hard and family-set success; where the run's
folder holds final_network.summary.json (compare's summary of its model_last.pt), the final
network's success through compare on each map set it ran.

Usage: scripts/stability.py [--reach 0.95] [--labels A,B,...] RUN [RUN ...]
"""
import argparse
import csv
import json
import os
import sys


def validation_file(path):
    if os.path.isdir(path):
        return os.path.join(path, "validation.csv")
    if path.endswith(".validation.csv"):
        return path
    raise SystemExit("stability: %s is not a training folder or a *.validation.csv file" % path)


def read(path):
    f = validation_file(path)
    if not os.path.exists(f):
        raise SystemExit("stability: no such file %s" % f)
    rows = []
    with open(f) as fh:
        for n, r in enumerate(csv.DictReader(fh), start=2):
            try:
                rows.append((int(r["episode"]), float(r["hard_success"]), float(r["generalization_success"])))
            except (KeyError, TypeError, ValueError):
                raise SystemExit("stability: %s:%d: not a validation.csv row" % (f, n))
    if not rows:
        raise SystemExit("stability: %s has no validation rows" % f)
    return rows


def final_network(path):
    """compare's success per map set of the run's final network, or None."""
    f = os.path.join(path, "final_network.summary.json") if os.path.isdir(path) else None
    if not f or not os.path.exists(f):
        return None
    try:
        return " / ".join("%s %.1f%%" % (r["maps"], 100 * r["success_rate"]) for r in json.load(open(f))["runs"])
    except (ValueError, KeyError, TypeError):
        raise SystemExit("stability: %s is not a compare summary.json" % f)


def summary(rows, reach):
    """(first episode with hard >= reach or None, lowest hard after it or None, last hard, last family)."""
    first = next((i for i, r in enumerate(rows) if r[1] >= reach - 1e-12), None)
    after = [r[1] for r in rows[first + 1:]] if first is not None else []
    return (rows[first][0] if first is not None else None, min(after) if after else None, rows[-1][1], rows[-1][2])


def pct(x):
    return "-" if x is None else "%.0f%%" % (100 * x)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--reach", type=float, default=0.95)
    ap.add_argument("--labels", default="")
    a = ap.parse_args()
    if not 0 < a.reach <= 1:
        raise SystemExit("stability: --reach must be in (0, 1]")
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        raise SystemExit("stability: %d labels for %d runs" % (len(labels), len(a.runs)))
    runs = [read(r) for r in a.runs]  # every input checked before a line is written
    finals = [final_network(r) for r in a.runs]
    extra = any(f is not None for f in finals)
    print("| run | checks | hard first >= %s at episode | lowest hard after it | last check: hard / family set |%s"
          % (pct(a.reach), " final network through compare |" if extra else ""))
    print("| --- | --- | --- | --- | --- |" + (" --- |" if extra else ""))
    for label, rows, fin in zip(labels, runs, finals):
        first, low, hard, fam = summary(rows, a.reach)
        print("| %s | %d | %s | %s | %s / %s |%s" % (label, len(rows), "never" if first is None else "{:,}".format(first),
                                                     pct(low), pct(hard), pct(fam),
                                                     (" %s |" % (fin or "-")) if extra else ""))


if __name__ == "__main__":
    sys.exit(main())
