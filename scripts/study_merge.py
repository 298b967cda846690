"""The study's merge: the compare groups' summary.json files become data/results/study.json
(format formation-bench-study/1) with every run, its model's variant and training seed
(`model_seed`), every paired comparison, and per variant the across-seed statistics (mean and
spread of success, the per-episode paired comparison against the full system pooled over seeds,
McNemar's exact test); the generated tables of docs/study.md are refreshed from it.

The merge refuses while a job of the plan is not done (naming it, and its failure if it
reported one), so partial results are never merged as complete; --partial merges what exists
and marks the study incomplete.
"""
import json
import math
import os
import re
import shutil
import statistics
import sys

from study_jobs import missing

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
    base = "full system" if base == "leader_per" else base
    return base + (" (last)" if last else "")


def label_of(r):
    """A short name: the ablation of a learned run (and its training seed, when not 1), else its
    controller spec."""
    if r.get("model"):
        name = "full system" if not r["ablation"] else ", ".join(r["ablation"])
        if r.get("model_seed", 1) != 1:
            name += " seed %d" % r["model_seed"]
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
            if r.get("model_seed", 1) != 1:
                paper = ""  # the paper's number stands beside seed 1's row
            rows.append([label_of(r), ci(r), paper] + success_cells(r)[1:])
        t[g] = table(rows, hdr)
    rows = []
    for r in by.get("full-maps", []):
        paper = PAPER_MAPS.get(r["maps"], "") if r.get("model_seed", 1) == 1 else ""
        rows.append([label_of(r), r["maps"], ci(r), paper] + success_cells(r)[1:])
    t["full-maps"] = table(rows, ["leader", "map set", "success % [95% CI]", "paper"] + hdr[3:])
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
    learned = {(r["group"], r["label"]): r for r in runs if r.get("model")}
    for p in study["paired"]:
        ra, rb = learned.get((p["group"], p["a"])), learned.get((p["group"], p["b"]))
        a = label_of(ra) if ra else short(p["a"])
        b = label_of(rb) if rb else short(p["b"])
        if ra and rb:  # two learned leaders: the full system against a variant of the same seed
            keep = "full" in (ra.get("variant"), rb.get("variant")) and ra.get("model_seed") == rb.get("model_seed")
        else:
            keep = a.startswith("full system") or b.startswith("full system") or \
                {a, b} in ({"ompl", "ompl:follower_aware=1"}, {"apf", "apf:waypoints=1"})
        if keep:
            rows.append([p["group"], p["maps"], str(p["delay"]), a, b, str(p["a_only"]), str(p["b_only"]),
                         "%.2g" % p["mcnemar_p"]])
    t["paired"] = table(rows, ["group", "map set", "delay", "A", "B", "A won, B lost", "B won, A lost", "McNemar p"])
    return t


def mcnemar_p(a_only, b_only):
    """Exact two-sided McNemar p-value: the binomial test of a_only among the discordant pairs."""
    n = a_only + b_only
    if n == 0:
        return 1.0
    k = min(a_only, b_only)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def model_of(run, plan):
    """(variant, seed, which) of a learned run's model, or None."""
    if not run.get("model"):
        return None
    return plan.models.get(run["model"]["path"])


def verdict(entry):
    """How strongly the seeds say the variant differs from the full system: the pooled McNemar p
    of the paired episodes, graded down when the seeds do not all point the same way (a
    difference carried by one training run is evidence about that run, not the variant)."""
    if entry["variant"] == "full":
        return "reference"
    n, d = len(entry["seeds"]), entry["paired_vs_full"]
    p = d["mcnemar_p"]
    if d["a_only"] + d["b_only"] == 0:
        return "no episode differs (%d seed%s)" % (n, "" if n == 1 else "s")
    side = "better" if d["b_only"] > d["a_only"] else "worse"
    diffs = [x for _, x in entry.get("per_seed_vs_full", [])]
    agree = sum(1 for x in diffs if (x > 0) == (side == "better") and x != 0)
    seeds = "%d seed%s" % (n, "" if n == 1 else "s")
    unanimous = bool(diffs) and agree == len(diffs)
    if n < 3:
        if p < 0.01:
            return "%s than the full system on these episodes (p = %.2g), but from %s only" % (side, p, seeds)
        return "no detectable difference (p = %.2g, %s)" % (p, seeds)
    if diffs:
        seeds += ", %d of %d %s" % (agree, len(diffs), side)
    if diffs and 2 * agree < len(diffs) and p < 0.05:
        return "seeds disagree: pooled %s (p = %.2g) but only %d of %d seeds %s" % (side, p, agree, len(diffs), side)
    if p < 0.001 and unanimous:
        grade = "strong evidence"
    elif p < 0.01 and (unanimous or p < 0.001):
        grade = "moderate evidence"
    elif p < 0.05:
        grade = "weak evidence"
    else:
        return "no detectable difference (p = %.2g, %s)" % (p, seeds)
    return "%s than the full system: %s (p = %.2g, %s)" % (side, grade, p, seeds)


def variant_entries(runs, paired, plan):
    """Per group, map set, delay and variant: success per seed, mean, spread, pooled McNemar."""
    cells = {}
    for r in runs:
        m = model_of(r, plan)
        if m:
            key = (r["group"], r["maps"], r["delay"], m[0], m[2])
            cells.setdefault(key, []).append((m[1], r))
    pair_index = {(p["group"], p["maps"], p["delay"], p["a"], p["b"]): p for p in paired}
    entries = []
    for (group, maps, delay, variant, which), seeded in sorted(cells.items(), key=lambda kv: (kv[0][0], kv[0][1], kv[0][2], plan_order(kv[0][3]))):
        seeded.sort(key=lambda x: x[0])
        rates = [r["success_rate"] for _, r in seeded]
        a_only = b_only = 0
        per_seed = []  # (seed, variant's success - full system's) on the same episodes
        for seed, r in seeded:  # full seed k against variant seed k, the same episodes
            full = [fr for fk, fr in cells.get((group, maps, delay, plan.full, which), []) if fk == seed]
            if variant == plan.full or not full:
                continue
            p = pair_index.get((group, maps, delay, full[0]["label"], r["label"]))
            if p:
                a_only, b_only = a_only + p["a_only"], b_only + p["b_only"]
                per_seed.append((seed, r["success_rate"] - full[0]["success_rate"]))
        entry = {"group": group, "maps": maps, "delay": delay, "variant": variant, "model": which,
                 "seeds": [s for s, _ in seeded], "success_rates": rates,
                 "success_mean": statistics.fmean(rates), "success_sd": statistics.stdev(rates) if len(rates) > 1 else 0.0,
                 "success_min": min(rates), "success_max": max(rates),
                 "paired_vs_full": {"a_only": a_only, "b_only": b_only, "mcnemar_p": mcnemar_p(a_only, b_only),
                                    "a": plan.full, "b": variant},
                 "per_seed_vs_full": per_seed}
        entry["verdict"] = verdict(entry)
        entries.append(entry)
    return entries


ORDER = ["full", "no-dueling", "no-per", "no-stacking", "no-golden-ratio", "no-follower-safety"]


def plan_order(variant):
    return ORDER.index(variant) if variant in ORDER else len(ORDER)


def seed_tables(study):
    """Per ablation group: one row per variant with each seed's success, the mean and spread, the
    pooled paired comparison with the full system and the verdict."""
    t = {}
    for group, paper_col in (("ablations-hard", "hard"), ("ablations-generalization", "generalization"),
                             ("ablations-last-hard", "hard")):
        rows = []
        for e in study["variants"]:
            if e["group"] != group:
                continue
            name = "full system" if e["variant"] == "full" else e["variant"]
            paper = PAPER_TABLE2.get(name, ("", ""))[0] if paper_col == "hard" else {"full system": "74.0", "no-follower-safety": "0.0"}.get(name, "–")
            per_seed = ", ".join("%d: %s" % (s, pct(x)) for s, x in zip(e["seeds"], e["success_rates"]))
            d = e["paired_vs_full"]
            paired = "–" if e["variant"] == "full" else "%d / %d, p = %.2g" % (d["a_only"], d["b_only"], d["mcnemar_p"])
            rows.append([name, per_seed, "%s ± %s" % (pct(e["success_mean"]), pct(e["success_sd"])), paper, paired, e["verdict"]])
        t["seeds-" + group] = table(rows, ["variant", "success % per seed", "mean ± sd over seeds", "paper",
                                           "pooled vs full system: full won / variant won", "verdict"])
    rows = []
    map_order = ["easy", "medium", "hard", "generalization"]
    for e in sorted(study["variants"], key=lambda e: map_order.index(e["maps"]) if e["maps"] in map_order else 99):
        if e["group"] == "full-maps" and e["variant"] == "full":
            per_seed = ", ".join("%d: %s" % (s, pct(x)) for s, x in zip(e["seeds"], e["success_rates"]))
            rows.append([e["maps"], per_seed, "%s ± %s" % (pct(e["success_mean"]), pct(e["success_sd"])),
                         "%s - %s" % (pct(e["success_min"]), pct(e["success_max"])), PAPER_MAPS.get(e["maps"], "")])
    t["seeds-full-maps"] = table(rows, ["map set", "success % per seed", "mean ± sd over seeds", "range", "paper"])
    return t


def merge(plan, root, partial=False):
    left = missing(plan.jobs, root)
    if left and not partial:
        why = ["%s (%s)" % (j.name, j.failure(root)) if j.failure(root) else j.name for j in left]
        raise SystemExit("study: cannot merge, %d job%s not done: %s" % (len(left), "" if len(left) == 1 else "s", "; ".join(why)))
    runs, paired = [], []
    for name, args, what in plan.groups:
        path = os.path.join(root, "build", "study", name, "summary.json")
        if not os.path.exists(path):
            print("study: %s has not run yet; left out" % name, file=sys.stderr)
            continue
        with open(path) as f:
            s = json.load(f)
        for r in s["runs"]:
            r["group"] = name
            m = model_of(r, plan)
            if m:
                r["variant"], r["model_seed"] = m[0], m[1]
            runs.append(r)
        for p in s.get("paired", []):
            p["group"] = name
            paired.append(p)
        for stem in plan.figures.get(name, []):
            for ext in ("png", "svg"):
                src = os.path.join(root, "build", "study", name, stem + "." + ext)
                if os.path.exists(src):
                    os.makedirs(os.path.join(root, "data", "results", "study"), exist_ok=True)
                    shutil.copyfile(src, os.path.join(root, "data", "results", "study", stem + "." + ext))
    study = {"format": "formation-bench-study/1", "plan": plan.name, "complete": not left, "seeds": plan.seeds(),
             "full_system": plan.full,
             "groups": [{"name": n, "compare": "compare " + " ".join(a), "what": w} for n, a, w in plan.groups],
             "runs": runs, "paired": paired}
    study["variants"] = variant_entries(runs, paired, plan)
    os.makedirs(os.path.join(root, "data", "results"), exist_ok=True)
    tmp = os.path.join(root, "data", "results", ".study.json.tmp")
    with open(tmp, "w") as f:
        json.dump(study, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(root, "data", "results", "study.json"))
    print("study: wrote data/results/study.json (%d runs, %d paired comparisons%s)" %
          (len(runs), len(paired), "" if not left else "; INCOMPLETE: %d jobs not done" % len(left)), file=sys.stderr)
    refresh_doc(os.path.join(root, "docs", "study.md"), study)
    return study


def refresh_doc(doc, study):
    if not os.path.exists(doc):
        return
    with open(doc) as f:
        text = f.read()
    generated = tables(study)
    generated.update(seed_tables(study))
    for key, body in generated.items():
        text = re.sub(r"(<!-- study:%s -->\n)(?:.*?\n)?(<!-- /study:%s -->)" % (re.escape(key), re.escape(key)),
                      lambda m: m.group(1) + body + "\n" + m.group(2), text, flags=re.S)
    tmp = doc + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, doc)
    print("study: refreshed the tables of docs/study.md", file=sys.stderr)
