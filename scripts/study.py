#!/usr/bin/env python3
"""The paper's study on the bench (`make study`, `make study-slurm`).

The study is a list of jobs (scripts/study_plan.py): trainings of Table 2's six variants with
each training seed, then the compare groups of docs/study.md, each defined by its command and
the files it writes. Run here, the missing jobs run in order (a training that stops early
resumes next time; a compare group whose folder holds the output of the same command is up to
date), then the merge writes data/results/study.json and refreshes the generated tables of
docs/study.md (scripts/study_merge.py). With --slurm DIR the missing jobs become Slurm job
arrays and a dependent merge job instead (scripts/study_slurm.py), submitted when sbatch exists.

Usage: scripts/study.py [--plan paper|tiny] [--seeds 1,2,3] [--only JOB[,JOB]] [--force]
                        [--threads N] [--max-minutes M] [--merge-only [--partial]] [--list]
       scripts/study.py --slurm DIR [--no-submit]
       scripts/study.py --task-file FILE --task I        (one array task, as Slurm runs it)

FB_STUDY_ROOT points the study at another tree (the tests run in scratch folders), FB_STUDY_BIN
at another folder of programs (default: ROOT/build/bin).
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_jobs  # noqa: E402
import study_merge  # noqa: E402
import study_plan  # noqa: E402
import study_slurm  # noqa: E402

ROOT = os.path.abspath(os.environ.get("FB_STUDY_ROOT") or os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.abspath(os.environ.get("FB_STUDY_BIN") or os.path.join(ROOT, "build", "bin"))


def parse():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plan", default="paper", help="paper (the study) or tiny (the tests' study)")
    ap.add_argument("--seeds", default="1,2,3", help="training seeds of every variant (paper plan)")
    ap.add_argument("--only", default="", help="comma-separated jobs to run (see --list)")
    ap.add_argument("--force", action="store_true", help="rerun jobs that are up to date")
    ap.add_argument("--threads", type=int, default=0, help="compare --threads (default: all cores)")
    ap.add_argument("--max-minutes", type=float, default=0, help="stop each training after this long (it resumes next run)")
    ap.add_argument("--merge-only", action="store_true", help="run nothing, just merge")
    ap.add_argument("--partial", action="store_true", help="merge although jobs are missing; study.json says complete: false")
    ap.add_argument("--list", action="store_true", help="list the jobs and their state")
    ap.add_argument("--slurm", metavar="DIR", help="write sbatch scripts for the missing jobs into DIR and submit them")
    ap.add_argument("--no-submit", action="store_true", help="with --slurm: write the scripts only")
    ap.add_argument("--task-file", help="a job list written by --slurm")
    ap.add_argument("--task", type=int, help="the index of the job to run in --task-file")
    a = ap.parse_args()
    try:
        a.seeds = [int(x) for x in a.seeds.split(",") if x]
    except ValueError:
        raise SystemExit("study: --seeds takes integers, e.g. 1,2,3")
    if not a.seeds or min(a.seeds) < 1:
        raise SystemExit("study: --seeds takes positive integers, e.g. 1,2,3")
    return a


def extra_args(a, kind):
    """Arguments that change how a job runs, never what it computes."""
    if kind == "compare":
        threads = a.threads or int(os.environ.get("SLURM_CPUS_PER_TASK", "0") or 0)
        return ["--threads", str(threads)] if threads else []
    return ["--max-minutes", str(a.max_minutes)] if a.max_minutes > 0 else []


def run_task(a, plan):
    with open(a.task_file) as f:
        names = json.load(f)
    if a.task is None or not 0 <= a.task < len(names):
        raise SystemExit("study: --task must be in [0, %d)" % len(names))
    job = study_jobs.job_by_name(plan.jobs, names[a.task])
    ok = study_jobs.run_job(job, ROOT, BIN, plan.jobs, extra_args(a, job.kind))
    raise SystemExit(0 if ok else 1)


def study_argv(a):
    """How a Slurm task calls this script back: the same plan and seeds."""
    return ["python3", os.path.abspath(__file__), "--plan", a.plan, "--seeds", ",".join(map(str, a.seeds))]


def main():
    a = parse()
    plan = study_plan.make_plan(a.plan, a.seeds)
    if a.task_file:
        return run_task(a, plan)
    if a.list:
        for j in plan.jobs:
            state = "done" if j.is_done(ROOT) else ("failed: " + j.failure(ROOT) if j.failure(ROOT) else "to do")
            print("%-40s %s" % (j.name, state))
        return
    if a.slurm:
        study_slurm.write(plan, ROOT, a.slurm, study_argv(a), not a.no_submit)
        return
    if not a.merge_only:
        only = [x for x in a.only.split(",") if x]
        for x in only:
            study_jobs.job_by_name(plan.jobs, x)
        if not os.path.exists(os.path.join(BIN, "compare")):
            raise SystemExit("study: %s is missing; run `make build` first" % os.path.join(BIN, "compare"))
        left = run_jobs(a, plan, only)
        if left and not a.partial:
            raise SystemExit("study: %d job%s not done: %s" % (len(left), "" if len(left) == 1 else "s", ", ".join(left)))
    study_merge.merge(plan, ROOT, partial=a.partial)


def run_jobs(a, plan, only):
    left = []
    for job in plan.jobs:
        if only and job.name not in only:
            continue
        left += study_jobs.run_local([job], ROOT, BIN, force=a.force, deps_from=plan.jobs,
                                     extra=extra_args(a, job.kind))
    return left


if __name__ == "__main__":
    main()
