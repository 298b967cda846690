#!/usr/bin/env python3
"""Model selection after training: which of a run's validated networks each rule keeps, and what
the kept network scores on episodes no rule has seen.

Each RUN is a train_leader output folder trained with --keep-validated. Every network of
RUN/validated/ goes through compare twice: on a test set (--test-seed, --episodes per map set:
the seeds and count of the README's compare figures by default) and on a selection set of other
episodes (--select-seed, --select-episodes). The rules:

  trainer   the run's own pick, model_best.pt (validation.csv's last row marked best)
  select    the best mean success over the maps on the selection set (ties: the earlier network)
  last      the last validated network
  oracle    the best mean success on the test set itself: an upper bound, not a rule

Writes OUT/NAME.csv per run (episode, the trainer's validation score, selection and test
success per map), with the default maps OUT/NAME.test.validation.csv (the test set in the form
of validation.csv, for plot_training), and OUT/selection.csv (one row per run and rule), and
prints the latter.

Usage: scripts/selection.py RUN [RUN ...] [--out DIR] [--maps hard,generalization]
                            [--episodes 500] [--test-seed 1] [--select-episodes 200]
                            [--select-seed 2] [--bin build/bin]
"""
import argparse
import csv
import filecmp
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fail(msg):
    print("selection: " + msg, file=sys.stderr)
    sys.exit(1)


def validated(run):
    """(episode, path) of every validated network of a run, in episode order."""
    folder = os.path.join(run, "validated")
    if not os.path.isdir(folder):
        fail(f"{run} has no validated/ folder (train it with --keep-validated)")
    nets = []
    for name in os.listdir(folder):
        m = re.fullmatch(r"episode-(\d+)\.pt", name)
        if m:
            nets.append((int(m.group(1)), os.path.join(folder, name)))
    if not nets:
        fail(f"{folder} holds no episode-N.pt")
    return sorted(nets)


def validation_rows(run):
    """episode -> (score, best flag) from the run's validation.csv."""
    path = os.path.join(run, "validation.csv")
    if not os.path.isfile(path):
        fail(f"{run} has no validation.csv")
    with open(path) as f:
        try:
            return {int(r["episode"]): (float(r["score"]), r["best"] == "1") for r in csv.DictReader(f)}
        except (KeyError, TypeError, ValueError):
            fail(f"{path} is not a validation.csv (episode, score and best columns)")


def success(binary, nets, maps, episodes, seed, out):
    """path -> {map set: success rate} for every network, from one compare run."""
    controllers = ",".join("dqn:model=" + p for _, p in nets)
    cmd = [binary, "--controllers", controllers, "--maps", maps, "--episodes", str(episodes),
           "--seed", str(seed), "--out", out, "--quiet"]
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail("compare failed: " + (r.stderr.strip().splitlines() or ["no message"])[-1])
    with open(os.path.join(out, "summary.json")) as f:
        runs = json.load(f)["runs"]
    rates = {}
    for row in runs:
        rates.setdefault(row["params"]["model"], {})[row["maps"]] = row["success_rate"]
    return rates


def mean(rates, maps):
    return sum(rates[m] for m in maps) / len(maps)


def write_test_validation(path, table):
    """The test set's success per network in the form of validation.csv (best: a new highest
    mean), so that plot_training draws it beside a run's own validation."""
    with open(path, "w") as f:
        f.write("episode,hard_success,generalization_success,score,best\n")
        top = -1.0
        for t in table:
            f.write(f"{t['episode']},{t['test_hard']},{t['test_generalization']},{t['test']},{int(t['test'] > top)}\n")
            top = max(top, t["test"])


def study(run, args, maps):
    nets = validated(run)
    rows = validation_rows(run)
    name = os.path.basename(os.path.normpath(run))
    work = os.path.join(args.out, name)
    binary = os.path.join(args.bin, "compare")
    test = success(binary, nets, args.maps, args.episodes, args.test_seed, os.path.join(work, "test"))
    sel = success(binary, nets, args.maps, args.select_episodes, args.select_seed, os.path.join(work, "select"))
    table = []
    for ep, path in nets:
        score, best = rows.get(ep, (float("nan"), False))
        table.append({"episode": ep, "path": path, "validation": score, "trainer_best": best,
                      **{f"select_{m}": sel[path][m] for m in maps}, **{f"test_{m}": test[path][m] for m in maps},
                      "select": mean(sel[path], maps), "test": mean(test[path], maps)})
    with open(os.path.join(args.out, name + ".csv"), "w", newline="") as f:
        fields = [k for k in table[0] if k != "path"]
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(table)
    if maps == ["hard", "generalization"]:
        write_test_validation(os.path.join(args.out, name + ".test.validation.csv"), table)
    best_file = os.path.join(run, "model_best.pt")
    trainer = [t for t in table if t["trainer_best"]]
    picks = {"trainer": trainer[-1] if trainer else None,
             "select": max(table, key=lambda t: (t["select"], -t["episode"])),
             "last": table[-1],
             "oracle": max(table, key=lambda t: (t["test"], -t["episode"]))}
    if picks["trainer"] and os.path.isfile(best_file) and not filecmp.cmp(best_file, picks["trainer"]["path"], shallow=False):
        fail(f"{run}: model_best.pt is not validated/episode-{picks['trainer']['episode']}.pt")
    return [{"run": name, "rule": rule, "episode": t["episode"],
             **{f"test_{m}": t[f"test_{m}"] for m in maps}, "test_mean": t["test"]}
            for rule, t in picks.items() if t]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "selection"))
    ap.add_argument("--maps", default="hard,generalization")
    ap.add_argument("--episodes", type=int, default=500)
    ap.add_argument("--test-seed", type=int, default=1)
    ap.add_argument("--select-episodes", type=int, default=200)
    ap.add_argument("--select-seed", type=int, default=2)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    args = ap.parse_args()
    if args.episodes < 1 or args.select_episodes < 1:
        fail("--episodes and --select-episodes must be at least 1")
    if args.test_seed == args.select_seed:
        fail("--test-seed and --select-seed must differ, or the selection sees the test episodes")
    maps = args.maps.split(",")
    os.makedirs(args.out, exist_ok=True)
    out = []
    for run in args.runs:
        out += study(run, args, maps)
    with open(os.path.join(args.out, "selection.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0]))
        w.writeheader()
        w.writerows(out)
    print("run".ljust(16) + "rule".ljust(9) + "episode".rjust(8) + "".join(m.rjust(16) for m in maps) + "mean".rjust(8))
    for r in out:
        print(r["run"].ljust(16) + r["rule"].ljust(9) + str(r["episode"]).rjust(8) +
              "".join(f"{100 * r['test_' + m]:15.1f}%" for m in maps) + f"{100 * r['test_mean']:7.1f}%")


if __name__ == "__main__":
    main()
