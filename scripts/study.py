#!/usr/bin/env python3
"""The paper's study on the bench (`make study`).

Runs `compare` for every group below, one output folder per group under build/study/, then merges
the groups' summary.json files into data/results/study.json (format formation-bench-study/1),
copies the figures to data/results/study/ and refreshes the generated tables of docs/RESULTS.md
(between `<!-- study:NAME -->` and `<!-- /study:NAME -->`).

A group whose folder already holds the output of the same command is not run again, so an
interrupted study continues where it stopped; --force reruns, --only runs some groups, --merge-only
just merges what is there. Every run in study.json carries the `compare` command (without --out)
that reproduces its numbers.

Usage: scripts/study.py [--only GROUP[,GROUP]] [--force] [--merge-only] [--threads N]
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

# The repository; FB_STUDY_ROOT points the study at another tree (the tests merge in a scratch folder).
ROOT = os.environ.get("FB_STUDY_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FULL = "data/models/leader_per.pt"  # the paper's full system: PER, dueling, stacking, golden ratio, follower safety
ABLATIONS = ["no-dueling", "no-per", "no-stacking", "no-golden-ratio", "no-follower-safety"]
LEARNED = ["dqn:model=" + FULL] + ["dqn:model=data/models/ablations/%s.pt" % a for a in ABLATIONS]
LEARNED_LAST = ["dqn:model=" + FULL.replace(".pt", "_last.pt")] + \
    ["dqn:model=data/models/ablations/%s_last.pt" % a for a in ABLATIONS]
BASELINES = ["apf", "apf:waypoints=1", "ompl", "ompl:follower_aware=1"]
FOUR_MAPS = "easy,medium,hard,generalization"

# (group, compare arguments, what it answers)
GROUPS = [
    ("ablations-hard", ["--controllers", ",".join(LEARNED), "--maps", "hard", "--episodes", "500"],
     "Table 2: the full system and each ablation on hard"),
    ("ablations-generalization", ["--controllers", ",".join(LEARNED), "--maps", "generalization", "--episodes", "500"],
     "Table 2's ablations on generalization maps"),
    ("ablations-last-hard", ["--controllers", ",".join(LEARNED_LAST), "--maps", "hard", "--episodes", "500"],
     "Table 2 with the networks at the end of training instead of the best validation models"),
    ("full-maps", ["--controllers", LEARNED[0], "--maps", FOUR_MAPS, "--episodes", "500"],
     "the full system on the fixed maps and on generalization"),
    ("full-extra", ["--controllers", LEARNED[0], "--maps", "data/maps/extra", "--episodes", "100"],
     "the full system on the hand-drawn rooms outside its training family"),
    ("baselines-maps", ["--controllers", ",".join([LEARNED[0]] + BASELINES), "--maps", FOUR_MAPS, "--episodes", "100"],
     "APF and OMPL (plain, follower-aware) beside the full system on all four map sets"),
    ("delay-sweep", ["--controllers", ",".join([LEARNED[0], LEARNED[5]] + BASELINES), "--maps", "hard",
                     "--delays", "0,2,4,6,8", "--episodes", "100"],
     "the follower's delay 0-8 decisions for every controller"),
    ("trajectories", ["--controllers", ",".join([LEARNED[0], LEARNED[5], "ompl", "ompl:follower_aware=1"]),
                      "--maps", "hard", "--episodes", "8", "--trajectories", "8"],
     "trajectory figure on hard (Figure 4)"),
]
FIGURES = {"delay-sweep": ["success_vs_delay", "formation_error"], "trajectories": ["trajectories"]}


def run_group(name, args, threads, force):
    out = os.path.join(ROOT, "build", "study", name)
    argv = [os.path.join(ROOT, "build", "bin", "compare")] + args + ["--quiet", "--out", out]
    if threads:
        argv += ["--threads", str(threads)]
    stamp = os.path.join(out, "command.txt")
    key = " ".join(args)
    if not force and os.path.exists(os.path.join(out, "summary.json")) and os.path.exists(stamp):
        with open(stamp) as f:
            if f.read().strip() == key:
                print("study: %s is up to date" % name, file=sys.stderr)
                return
    print("study: running %s: compare %s" % (name, key), file=sys.stderr)
    t0 = time.time()
    res = subprocess.run(argv, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        sys.stderr.write(res.stderr)
        raise SystemExit("study: compare failed for %s (exit %d)" % (name, res.returncode))
    with open(os.path.join(out, "table.txt"), "w") as f:
        f.write(res.stdout)
    with open(stamp, "w") as f:
        f.write(key + "\n")
    print("study: %s done in %.0f s" % (name, time.time() - t0), file=sys.stderr)


def pct(x):
    return "%.1f" % (100.0 * x)


def ci(r, key="success_rate"):
    lo, hi = r[key + "_ci95"]
    return "%s [%s, %s]" % (pct(r[key]), pct(lo), pct(hi))


def pm(mean, std, digits):
    return ("%." + str(digits) + "f ± %." + str(digits) + "f") % (mean, std)


def short(label):
    """A controller label with its model file reduced to the variant's name."""
    m = re.match(r"dqn:model=(?:.*/)?([^/]+)\.pt$", label)
    if not m:
        return label
    name = m.group(1)
    last = name.endswith("_last")
    base = name[:-len("_last")] if last else name
    base = "full system" if base == os.path.splitext(os.path.basename(FULL))[0] else base
    return base + (" (last)" if last else "")


def label_of(r):
    """A short name: the ablation of a learned run, else its controller spec."""
    if r.get("model"):
        name = "full system" if not r["ablation"] else ", ".join(r["ablation"])
        return name + (" (last)" if r["model"]["path"].endswith("_last.pt") else "")
    return r["label"]


def table(rows, header):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join([" --- "] * len(header)) + "|"]
    out += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(out)


def success_cells(r):
    time_cell = pm(r["time_mean_s"], r["time_std_s"], 1) if r["success_rate"] > 0 else "–"
    split = "/".join(pct(r[k]) for k in ("leader_collision_rate", "follower_collision_rate", "pair_collision_rate"))
    return [ci(r), "%s (%s)" % (pct(r["collision_rate"]), split), pct(r["timeout_rate"]), time_cell,
            pm(r["final_dist_mean_m"], r["final_dist_std_m"], 2), "%.2f" % r["follower_min_clearance_mean_m"],
            "%.2f" % r["follower_buffer_time_mean_s"]]


PAPER_TABLE2 = {"full system": ("100.0", "0.0"), "no-dueling": ("71.2", "28.8"), "no-golden-ratio": ("0.0", "100.0"),
                "no-per": ("100.0", "0.0"), "no-stacking": ("0.0", "100.0"), "no-follower-safety": ("0.0", "81.4")}
PAPER_MAPS = {"easy": "100", "medium": "100", "hard": "100", "generalization": "74.0"}


def tables(study):
    runs = study["runs"]
    by = {}
    for r in runs:
        by.setdefault(r["group"], []).append(r)
    t = {}
    hdr = ["leader", "success % [95% CI]", "paper", "collisions % (L/F/P)", "timeouts %", "time s (mean ± sd)",
           "final dist m", "follower min clearance m", "follower in 0.40 m buffer s"]
    for g, maps in (("ablations-hard", "hard"), ("ablations-generalization", "generalization"),
                    ("ablations-last-hard", "hard")):
        rows = []
        for r in by.get(g, []):
            name = label_of(r).replace(" (last)", "")
            paper = PAPER_TABLE2.get(name, ("", ""))[0] if maps == "hard" else {"full system": "74.0", "no-follower-safety": "0.0"}.get(name, "–")
            rows.append([label_of(r), ci(r), paper] + success_cells(r)[1:])
        t[g] = table(rows, hdr)
    rows = []
    for r in by.get("full-maps", []):
        rows.append([r["maps"], ci(r), PAPER_MAPS.get(r["maps"], "")] + success_cells(r)[1:])
    t["full-maps"] = table(rows, ["map set", "success % [95% CI]", "paper"] + hdr[3:])
    rows = []
    for r in by.get("baselines-maps", []):
        rows.append([label_of(r), r["maps"], ci(r), pct(r["collision_rate"]), pct(r["timeout_rate"]),
                     pm(r["formation_error_mean_m"], r["formation_error_std_m"], 2), "%.2f" % r["follower_min_clearance_mean_m"],
                     "%.2f" % r["planning_time_mean_s"]])
    t["baselines-maps"] = table(rows, ["leader", "map set", "success % [95% CI]", "collisions %", "timeouts %",
                                       "formation error m", "follower min clearance m", "planning s/episode"])
    sweep = by.get("delay-sweep", [])
    delays = sorted({r["delay"] for r in sweep})
    names = []
    for r in sweep:
        if label_of(r) not in names:
            names.append(label_of(r))
    rows = []
    for n in names:
        cells = [n]
        for d in delays:
            rs = [r for r in sweep if label_of(r) == n and r["delay"] == d]
            cells.append(ci(rs[0]) + "; err %.2f" % rs[0]["formation_error_mean_m"] if rs else "")
        rows.append(cells)
    t["delay-sweep"] = table(rows, ["leader"] + ["delay %d: success %% [CI]; formation error m" % d for d in delays])
    rows = []
    for p in study["paired"]:
        a, b = short(p["a"]), short(p["b"])
        if a.startswith("full system") or b.startswith("full system") or {a, b} in ({"ompl", "ompl:follower_aware=1"}, {"apf", "apf:waypoints=1"}):
            rows.append([p["group"], p["maps"], str(p["delay"]), a, b, str(p["a_only"]), str(p["b_only"]),
                         "%.2g" % p["mcnemar_p"]])
    t["paired"] = table(rows, ["group", "map set", "delay", "A", "B", "A won, B lost", "B won, A lost", "McNemar p"])
    return t


def merge():
    runs, paired = [], []
    for name, args, what in GROUPS:
        path = os.path.join(ROOT, "build", "study", name, "summary.json")
        if not os.path.exists(path):
            print("study: %s has not run yet; left out" % name, file=sys.stderr)
            continue
        with open(path) as f:
            s = json.load(f)
        for r in s["runs"]:
            r["group"] = name
            runs.append(r)
        for p in s.get("paired", []):
            p["group"] = name
            paired.append(p)
        for stem in FIGURES.get(name, []):
            for ext in ("png", "svg"):
                src = os.path.join(ROOT, "build", "study", name, stem + "." + ext)
                if os.path.exists(src):
                    os.makedirs(os.path.join(ROOT, "data", "results", "study"), exist_ok=True)
                    shutil.copyfile(src, os.path.join(ROOT, "data", "results", "study", stem + "." + ext))
    study = {"format": "formation-bench-study/1", "full_system": FULL,
             "groups": [{"name": n, "compare": "compare " + " ".join(a), "what": w} for n, a, w in GROUPS],
             "runs": runs, "paired": paired}
    os.makedirs(os.path.join(ROOT, "data", "results"), exist_ok=True)
    tmp = os.path.join(ROOT, "data", "results", ".study.json.tmp")
    with open(tmp, "w") as f:
        json.dump(study, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(ROOT, "data", "results", "study.json"))
    print("study: wrote data/results/study.json (%d runs, %d paired comparisons)" % (len(runs), len(paired)),
          file=sys.stderr)
    doc = os.path.join(ROOT, "docs", "RESULTS.md")
    if os.path.exists(doc):
        with open(doc) as f:
            text = f.read()
        for key, body in tables(study).items():
            text = re.sub(r"(<!-- study:%s -->\n)(?:.*?\n)?(<!-- /study:%s -->)" % (re.escape(key), re.escape(key)),
                          lambda m: m.group(1) + body + "\n" + m.group(2), text, flags=re.S)
        tmp = doc + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, doc)
        print("study: refreshed the tables of docs/RESULTS.md", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="comma-separated groups: " + ", ".join(g[0] for g in GROUPS))
    ap.add_argument("--force", action="store_true", help="rerun groups that are up to date")
    ap.add_argument("--merge-only", action="store_true", help="do not run compare, just merge")
    ap.add_argument("--threads", type=int, default=0, help="compare --threads (default: all cores)")
    a = ap.parse_args()
    names = [g[0] for g in GROUPS]
    only = [x for x in a.only.split(",") if x]
    for x in only:
        if x not in names:
            raise SystemExit("study: unknown group '%s' (known: %s)" % (x, ", ".join(names)))
    if not a.merge_only and not os.path.exists(os.path.join(ROOT, "build", "bin", "compare")):
        raise SystemExit("study: build/bin/compare is missing; run `make build` first")
    if not a.merge_only:
        for name, args, _ in GROUPS:
            if not only or name in only:
                run_group(name, args, a.threads, a.force)
    merge()


if __name__ == "__main__":
    main()
