"""The study on a Slurm cluster: one `sbatch --array` per job kind (trainings, then compare
groups, each task picking its job by SLURM_ARRAY_TASK_ID), and a merge job, chained with
--dependency=afterok so the compare array starts when every training succeeded and the merge
when every comparison did. Only the jobs not yet done are submitted, so running it again after a
failure submits what is missing. Resource requests per kind come from RESOURCES.
"""
import json
import os
import shutil
import stat
import subprocess
import sys

from study_jobs import missing

# Per job kind: cpus per task, memory, time limit (a training of 40,000 episodes takes about
# 35 minutes on two cores; a compare group up to 30).
RESOURCES = {
    "paper": {"train": ("2", "4G", "03:00:00"), "compare": ("2", "2G", "02:00:00"), "merge": ("1", "1G", "00:15:00")},
    "tiny": {"train": ("1", "500M", "00:10:00"), "compare": ("1", "500M", "00:10:00"), "merge": ("1", "200M", "00:05:00")},
}


def array_script(kind, jobs, folder, root, study_argv, resources):
    cpus, mem, time_limit = resources
    lines = ["#!/bin/bash",
             "#SBATCH --job-name=fb-study-%s" % kind,
             "#SBATCH --array=0-%d" % (len(jobs) - 1),
             "#SBATCH --cpus-per-task=%s" % cpus,
             "#SBATCH --mem=%s" % mem,
             "#SBATCH --time=%s" % time_limit,
             "#SBATCH --output=%s/logs/%s-%%a.out" % (folder, kind),
             "# Task i runs job i of %s-jobs.json:" % kind]
    lines += ["#   %d: %s" % (i, j.name) for i, j in enumerate(jobs)]
    lines += ["set -eu", "cd %s" % sh(root),
              "exec %s --task-file %s --task \"$SLURM_ARRAY_TASK_ID\"" %
              (" ".join(sh(a) for a in study_argv), sh(os.path.join(folder, kind + "-jobs.json")))]
    return "\n".join(lines) + "\n"


def merge_script(folder, root, study_argv, resources):
    cpus, mem, time_limit = resources
    return "\n".join(["#!/bin/bash", "#SBATCH --job-name=fb-study-merge", "#SBATCH --cpus-per-task=%s" % cpus,
                      "#SBATCH --mem=%s" % mem, "#SBATCH --time=%s" % time_limit,
                      "#SBATCH --output=%s/logs/merge.out" % folder, "set -eu", "cd %s" % sh(root),
                      "exec %s --merge-only" % " ".join(sh(a) for a in study_argv)]) + "\n"


def submit_script(kinds):
    """Submits the arrays in order, each after the previous one succeeded, then the merge."""
    lines = ["#!/bin/bash", "# Written by scripts/study.py --slurm: submits the study's missing jobs.", "set -eu",
             'cd "$(dirname "$0")"', "dep=()"]
    for kind in kinds:
        lines += ['id=$(sbatch --parsable "${dep[@]}" %s.sbatch)' % kind, 'id=${id%%;*}',
                  'echo "submitted %s array: job $id"' % kind, 'echo "$id" > %s.jobid' % kind,
                  'dep=(--dependency=afterok:$id)']
    lines += ['id=$(sbatch --parsable "${dep[@]}" merge.sbatch)', 'id=${id%%;*}', 'echo "submitted merge: job $id"',
              'echo "$id" > merge.jobid']
    return "\n".join(lines) + "\n"


def sh(s):
    """A shell word."""
    return "'" + str(s).replace("'", "'\\''") + "'"


def write(plan, root, folder, study_argv, submit):
    """Writes FOLDER/{train,compare}.sbatch, merge.sbatch, submit.sh and the task lists; runs
    submit.sh when `submit` and sbatch is on the PATH. Returns the folder."""
    folder = os.path.abspath(folder)
    os.makedirs(os.path.join(folder, "logs"), exist_ok=True)
    todo = missing(plan.jobs, root)
    resources = RESOURCES.get(plan.name, RESOURCES["paper"])
    kinds = []
    for kind in ("train", "compare"):
        jobs = [j for j in todo if j.kind == kind]
        path = os.path.join(folder, kind + ".sbatch")
        if not jobs:
            if os.path.exists(path):
                os.remove(path)
            continue
        with open(os.path.join(folder, kind + "-jobs.json"), "w") as f:
            json.dump([j.name for j in jobs], f, indent=1)
        with open(path, "w") as f:
            f.write(array_script(kind, jobs, folder, root, study_argv, resources[kind]))
        kinds.append(kind)
    with open(os.path.join(folder, "merge.sbatch"), "w") as f:
        f.write(merge_script(folder, root, study_argv, resources["merge"]))
    submit_sh = os.path.join(folder, "submit.sh")
    with open(submit_sh, "w") as f:
        f.write(submit_script(kinds))
    os.chmod(submit_sh, os.stat(submit_sh).st_mode | stat.S_IXUSR)
    print("study: %d of %d jobs to run on Slurm (%s); scripts in %s" %
          (len(todo), len(plan.jobs), ", ".join("%d %s" % (len([j for j in todo if j.kind == k]), k) for k in kinds) or "none",
           folder), file=sys.stderr)
    if submit and shutil.which("sbatch"):
        subprocess.run(["bash", submit_sh], check=True)
    elif submit:
        print("study: sbatch not found; submit with: bash %s" % submit_sh, file=sys.stderr)
    return folder
