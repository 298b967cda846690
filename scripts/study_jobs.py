"""The study as a list of jobs (SPEC section 9): each job is a command and the files it writes,
so that any subset can run anywhere (here, or as one task of a Slurm array) and the merge gives
the same study.json whatever ran where.

A job's state lives in build/study/jobs/NAME/: `failed.txt` (exit status and the tail of its
stderr, until the job next succeeds) and `log.txt`. A job is done when its outputs exist and, for
jobs that keep a stamp (compare groups: `command.txt` beside their summary), the stamp holds the
same key; committed outputs (the shipped models) count as done.
"""
import os
import gzip
import shutil
import subprocess
import sys
import time


class Job:
    """One unit of the study: `argv` (program name first, found in the bin folder) writes `outputs`
    (paths relative to the study root); `deps` name the jobs whose outputs it reads."""

    def __init__(self, name, kind, argv, outputs, deps=(), install=None, stamp=None, key=None):
        self.name, self.kind, self.argv, self.outputs = name, kind, list(argv), list(outputs)
        self.deps = list(deps)
        self.install = dict(install or {})  # after success: copy src -> dst (relative to the root)
        self.stamp = stamp                  # a file (relative to the root) holding key() once done, or None
        self._key = key

    def key(self):
        """What defines the job's result (for compare: its arguments without --out)."""
        return self._key if self._key is not None else " ".join(self.argv)

    def state_dir(self, root):
        return os.path.join(root, "build", "study", "jobs", self.name.replace("/", "_"))

    def is_done(self, root):
        if not all(os.path.exists(os.path.join(root, p)) for p in self.outputs):
            return False
        if not self.stamp:
            return True
        path = os.path.join(root, self.stamp)
        if not os.path.exists(path):
            return False
        with open(path) as f:
            return f.read().strip() == self.key()

    def failure(self, root):
        """The failure this job last reported, or None."""
        path = os.path.join(self.state_dir(root), "failed.txt")
        if not os.path.exists(path):
            return None
        with open(path) as f:
            return f.read().strip()


def job_by_name(jobs, name):
    for j in jobs:
        if j.name == name:
            return j
    raise SystemExit("study: no job '%s' (jobs: %s)" % (name, ", ".join(j.name for j in jobs)))


def missing(jobs, root):
    return [j for j in jobs if not j.is_done(root)]


def run_job(job, root, bin_dir, jobs, extra=()):
    """Runs one job whose dependencies are done; records done.txt or failed.txt. Returns True on
    success. A training stopped before its last episode (--max-minutes, a Slurm time limit) is not
    done and resumes on the next run."""
    for d in job.deps:
        if not job_by_name(jobs, d).is_done(root):
            raise SystemExit("study: %s needs %s, which is not done" % (job.name, d))
    state = job.state_dir(root)
    os.makedirs(state, exist_ok=True)
    for stale in [os.path.join(state, "failed.txt")] + ([os.path.join(root, job.stamp)] if job.stamp else []):
        if os.path.exists(stale):
            os.remove(stale)
    argv = [os.path.join(bin_dir, job.argv[0])] + job.argv[1:] + list(extra)
    print("study: running %s: %s" % (job.name, job.key()), file=sys.stderr)
    t0 = time.time()
    res = subprocess.run(argv, cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    with open(os.path.join(state, "log.txt"), "w") as f:
        f.write(res.stdout + res.stderr)
    if res.returncode != 0:
        tail = "\n".join(res.stderr.strip().splitlines()[-5:])
        with open(os.path.join(state, "failed.txt"), "w") as f:
            f.write("exit %d: %s\n" % (res.returncode, tail))
        print("study: %s failed (exit %d): %s" % (job.name, res.returncode, tail), file=sys.stderr)
        return False
    if job.kind == "train" and "(finished)" not in res.stdout:
        print("study: %s stopped before its last episode; run again to resume it" % job.name, file=sys.stderr)
        return False
    if job.kind == "compare":
        with open(os.path.join(root, job.outputs[0].replace("summary.json", "table.txt")), "w") as f:
            f.write(res.stdout)
    for src, dst in job.install.items():
        os.makedirs(os.path.dirname(os.path.join(root, dst)), exist_ok=True)
        if dst.endswith(".gz"):  # logs are kept compressed
            with open(os.path.join(root, src), "rb") as i, gzip.GzipFile(os.path.join(root, dst) + ".tmp", "wb", 9, mtime=0) as o:
                shutil.copyfileobj(i, o)
        else:
            shutil.copyfile(os.path.join(root, src), os.path.join(root, dst) + ".tmp")
        os.replace(os.path.join(root, dst) + ".tmp", os.path.join(root, dst))
    lost = [p for p in job.outputs if not os.path.exists(os.path.join(root, p))]
    if lost:
        with open(os.path.join(state, "failed.txt"), "w") as f:
            f.write("outputs missing after success: %s\n" % ", ".join(lost))
        return False
    if job.stamp:
        with open(os.path.join(root, job.stamp), "w") as f:
            f.write(job.key() + "\n")
    print("study: %s done in %.0f s" % (job.name, time.time() - t0), file=sys.stderr)
    return True


def run_local(jobs, root, bin_dir, force=False, deps_from=None, extra=()):
    """Runs `jobs` that are not done (all of them with `force`) in list order, trainings before the
    comparisons that need them; `deps_from` is the whole plan. Returns the names of the jobs that
    did not finish."""
    plan = deps_from or jobs
    left = []
    for job in jobs:
        if job.is_done(root) and not force:
            print("study: %s is up to date" % job.name, file=sys.stderr)
            continue
        waiting = [d for d in job.deps if not job_by_name(plan, d).is_done(root)]
        if waiting:
            print("study: %s waits for %s" % (job.name, ", ".join(waiting)), file=sys.stderr)
            left.append(job.name)
            continue
        if not run_job(job, root, bin_dir, plan, extra):
            left.append(job.name)
    return left
