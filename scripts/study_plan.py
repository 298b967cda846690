"""The study's plans: the job list of the paper's study (Table 2's variants over several
training seeds, then the compare groups of docs/study.md) and a tiny plan that the Slurm test
runs in seconds. A plan knows every learned model it uses, by variant and training seed.
"""
from study_jobs import Job

ABLATIONS = ["no-dueling", "no-per", "no-stacking", "no-golden-ratio", "no-follower-safety"]
VARIANTS = ["full"] + ABLATIONS
BASELINES = ["apf", "apf:waypoints=1", "ompl", "ompl:follower_aware=1"]
FOUR_MAPS = "easy,medium,hard,generalization"


class Plan:
    def __init__(self, name, jobs, groups, models, figures, full="full"):
        self.name, self.jobs, self.groups, self.models, self.figures = name, jobs, groups, models, figures
        self.full = full  # the variant every other is compared with

    def seeds(self):
        return sorted({seed for _, seed, _ in self.models.values()})


def compare_job(group, args, deps):
    out = "build/study/" + group
    return Job("compare/" + group, "compare", ["compare"] + args + ["--quiet", "--out", out],
               outputs=[out + "/summary.json"], deps=deps, stamp=out + "/command.txt", key=" ".join(args))


def train_job(variant, seed, base, train_args, out):
    """A training whose best and last networks and logs are installed as BASE.pt, BASE_last.pt, ..."""
    install = {out + "/model_best.pt": base + ".pt", out + "/model_last.pt": base + "_last.pt",
               out + "/training.csv": base + ".training.csv.gz", out + "/validation.csv": base + ".validation.csv",
               out + "/settings.yaml": base + ".settings.yaml"}
    argv = ["train_leader"] + train_args + ["--seed", str(seed), "--out", out, "--resume"]
    return Job("train/%s/seed-%d" % (variant, seed), "train", argv, outputs=[base + ".pt", base + "_last.pt"],
               install=install)


def paper_model(variant, seed):
    """Seed 1 is the committed study (leader_per.pt, ablations/); other seeds go to seeds/seed-K/."""
    if seed == 1:
        return "data/models/leader_per" if variant == "full" else "data/models/ablations/" + variant
    return "data/models/seeds/seed-%d/%s" % (seed, variant)


def paper_plan(seeds):
    """Table 2's six variants trained with each seed (40,000 curriculum episodes, the paper's
    settings), and the compare groups: the ablation groups and the full system's map group take
    every seed, the baseline, extra-room, delay and trajectory groups the seed-1 models."""
    jobs, models = [], {}
    for v in VARIANTS:
        for k in seeds:
            base = paper_model(v, k)
            args = ["--curriculum", "--episodes", "40000", "--envs", "12"] + ([] if v == "full" else ["--ablation", v])
            jobs.append(train_job(v, k, base, args, "runs/study/train/%s-seed-%d" % (v, k)))
            models[base + ".pt"] = (v, k, "best")
            models[base + "_last.pt"] = (v, k, "last")

    def dqn(v, k, last=False):
        return "dqn:model=" + paper_model(v, k) + ("_last" if last else "") + ".pt"

    def trained(pairs):
        return ["train/%s/seed-%d" % p for p in pairs]

    every = [(v, k) for v in VARIANTS for k in seeds]
    one = [("full", 1), ("no-follower-safety", 1)]
    full_seeds = [("full", k) for k in seeds]
    groups = [
        ("ablations-hard", ["--controllers", ",".join(dqn(v, k) for v, k in every), "--maps", "hard", "--episodes", "500"],
         "Table 2: the full system and each ablation on hard", every),
        ("ablations-generalization", ["--controllers", ",".join(dqn(v, k) for v, k in every), "--maps", "generalization",
                                      "--episodes", "500"], "Table 2's ablations on generalization maps", every),
        ("ablations-last-hard", ["--controllers", ",".join(dqn(v, k, True) for v, k in every), "--maps", "hard",
                                 "--episodes", "500"],
         "Table 2 with the networks at the end of training instead of the best validation models", every),
        ("full-maps", ["--controllers", ",".join(dqn(v, k) for v, k in full_seeds), "--maps", FOUR_MAPS, "--episodes", "500"],
         "the full system on the fixed maps and on generalization", full_seeds),
        ("full-extra", ["--controllers", dqn("full", 1), "--maps", "data/maps/extra", "--episodes", "100"],
         "the full system on the hand-drawn rooms outside its training family", one[:1]),
        ("baselines-maps", ["--controllers", ",".join([dqn("full", 1)] + BASELINES), "--maps", FOUR_MAPS, "--episodes", "100"],
         "APF and OMPL (plain, follower-aware) beside the full system on all four map sets", one[:1]),
        ("delay-sweep", ["--controllers", ",".join([dqn(*one[0]), dqn(*one[1])] + BASELINES), "--maps", "hard",
                         "--delays", "0,2,4,6,8", "--episodes", "100"],
         "the follower's delay 0-8 decisions for every controller", one),
        ("trajectories", ["--controllers", ",".join([dqn(*one[0]), dqn(*one[1]), "ompl", "ompl:follower_aware=1"]),
                          "--maps", "hard", "--episodes", "8", "--trajectories", "8"],
         "trajectory figure on hard (Figure 4)", one),
    ]
    for name, args, _, used in groups:
        jobs.append(compare_job(name, args, trained(used)))
    figures = {"delay-sweep": ["success_vs_delay", "formation_error"], "trajectories": ["trajectories"]}
    return Plan("paper", jobs, [(n, a, w) for n, a, w, _ in groups], models, figures)


def tiny_plan():
    """Two trainings of a few dozen episodes (seeds 1 and 2 of one variant) and one compare of a
    few episodes: the whole study's machinery in seconds, for the tests."""
    jobs, models = [], {}
    train_args = ["--maps", "easy", "--episodes", "24", "--envs", "2", "--hidden", "16", "--head", "8", "--buffer",
                  "1000", "--batch", "16", "--learning-starts", "32", "--validate-every", "12", "--validation-episodes", "2"]
    for k in (1, 2):
        base = "data/models/seeds/seed-%d/full" % k
        jobs.append(train_job("full", k, base, train_args, "runs/study/train/full-seed-%d" % k))
        models[base + ".pt"] = ("full", k, "best")
        models[base + "_last.pt"] = ("full", k, "last")
    args = ["--controllers", ",".join("dqn:model=data/models/seeds/seed-%d/full.pt" % k for k in (1, 2)), "--maps", "easy",
            "--episodes", "4"]
    jobs.append(compare_job("tiny", args, ["train/full/seed-1", "train/full/seed-2"]))
    return Plan("tiny", jobs, [("tiny", args, "the tiny study's one comparison")], models, {})


def make_plan(name, seeds):
    if name == "paper":
        return paper_plan(seeds)
    if name == "tiny":
        return tiny_plan()
    raise SystemExit("study: unknown plan '%s' (known: paper, tiny)" % name)
