#!/usr/bin/env bash
# The study on a real single-node Slurm cluster: slurm_test.sh BIN_DIR SOURCE_DIR
#
# Starts munged, slurmctld and slurmd on localhost with a configuration of its own (no cgroups;
# the node's CPUs and memory from `slurmd -C`), submits the tiny study (two trainings, one
# compare, the merge) as job arrays, waits for it, and requires the same study.json as the same
# study run locally, up to timing fields. Then a failing compare task: the merge must refuse and
# name the job; after the fault is repaired a resubmission runs only the missing job. Everything
# is stopped and removed at the end. If Slurm cannot start here, the test fails with the reason.
set -u
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
work=$(mktemp -d)
fail() { echo "FAIL: $*"; for f in "$work"/slurm/*.log; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done; exit 1; }

# Where Slurm cannot run (no packages, not root) the test is skipped (CTest: exit 77), except in CI
# (CI=true), where it must run.
skip() {
  [ "${CI:-}" = "true" ] && fail "$* (CI must run this test)"
  echo "SKIP: $*"
  exit 77
}
for p in munged slurmctld slurmd sbatch scancel scontrol sinfo; do
  command -v "$p" >/dev/null || skip "$p not found: install slurm-wlm and munge (scripts/install_deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root here (SlurmdUser=root)"

stop() {
  for d in slurmd slurmctld munged; do
    [ -f "$work/slurm/$d.pid" ] && kill "$(cat "$work/slurm/$d.pid")" 2>/dev/null
  done
  sleep 1
  for d in slurmd slurmctld munged; do
    [ -f "$work/slurm/$d.pid" ] && kill -9 "$(cat "$work/slurm/$d.pid")" 2>/dev/null
  done
  rm -rf "$work"
}
trap stop EXIT

# munge: a key of our own, mode 400, a socket of our own.
c="$work/slurm"
mkdir -p "$c/state" "$c/spool"
head -c 1024 /dev/urandom >"$c/munge.key" && chmod 400 "$c/munge.key"
munged --force --key-file="$c/munge.key" --socket="$c/munge.socket" --pid-file="$c/munged.pid" \
  --log-file="$c/munged.log" --seed-file="$c/munge.seed" || fail "munged did not start"

# Two free ports, and the node as slurmd sees it (a larger RealMemory would drain the node).
read -r ctld_port d_port < <(python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1", 0)) for x in s]
print(*[x.getsockname()[1] for x in s])')
node=$(slurmd -C | head -1)
name=$(sed -n 's/.*NodeName=\([^ ]*\).*/\1/p' <<<"$node")
cpus=$(sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' <<<"$node")
mem=$(sed -n 's/.* RealMemory=\([0-9]*\).*/\1/p' <<<"$node")
[ -n "$name" ] && [ -n "$cpus" ] && [ -n "$mem" ] || fail "cannot read the node from slurmd -C: $node"
cat >"$c/slurm.conf" <<EOF
ClusterName=fbtest
SlurmctldHost=$name(127.0.0.1)
AuthType=auth/munge
AuthInfo=socket=$c/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
StateSaveLocation=$c/state
SlurmdSpoolDir=$c/spool
SlurmctldPidFile=$c/slurmctld.pid
SlurmdPidFile=$c/slurmd.pid
SlurmctldLogFile=$c/slurmctld.log
SlurmdLogFile=$c/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/builtin
MinJobAge=3600
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$name NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=fbtest Nodes=$name Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$c/slurm.conf"
slurmctld || fail "slurmctld did not start"
slurmd || fail "slurmd did not start"
for _ in $(seq 1 60); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.5; done
sinfo -h -o %t | grep -q idle || fail "the node did not come up idle: $(sinfo -h 2>&1)"

# wait_job ID: until the job has ended; prints its state.
wait_job() {
  local state=""
  for _ in $(seq 1 600); do
    state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1)
    case "$state" in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) echo "$state"; return 0 ;; esac
    sleep 0.5
  done
  echo "still ${state:-unknown} after 300 s"
}

study() { FB_STUDY_ROOT="$1" FB_STUDY_BIN="$bin" python3 "$src/scripts/study.py" --plan tiny "${@:2}"; }

# The same tiny study, locally and on Slurm.
mkdir -p "$work/local" "$work/cluster"
study "$work/local" 2>"$work/local.err" || { cat "$work/local.err"; fail "local tiny study"; }
study "$work/cluster" --slurm "$work/cluster/slurm" 2>"$work/submit.err" >"$work/submit.out" || { cat "$work/submit.err"; fail "submit"; }
grep -q "3 of 3 jobs to run on Slurm (2 train, 1 compare)" "$work/submit.err" || { cat "$work/submit.err"; fail "expected 2 trainings and 1 compare"; }
grep -q "#SBATCH --array=0-1" "$work/cluster/slurm/train.sbatch" || fail "train array"
grep -q "SLURM_ARRAY_TASK_ID" "$work/cluster/slurm/train.sbatch" || fail "array task id"
merge=$(cat "$work/cluster/slurm/merge.jobid")
state=$(wait_job "$merge")
[ "$state" = COMPLETED ] || { cat "$work"/cluster/slurm/logs/* 2>/dev/null | tail -30; fail "merge job: $state"; }
[ -s "$work/cluster/slurm/logs/train-0.out" ] && [ -s "$work/cluster/slurm/logs/compare-0.out" ] || fail "per-task logs"

same_study() {
  python3 - "$work/local/data/results/study.json" "$1" <<'PY' || fail "study.json differs between local and Slurm"
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not (k.startswith("decision_time") or k.startswith("planning_time"))}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
a, b = (strip(json.load(open(p))) for p in sys.argv[1:])
assert a["complete"] and b["complete"], "incomplete study"
assert [r["model_seed"] for r in a["runs"]] == [1, 2], a["runs"]
assert a == b, "differs"
PY
}
same_study "$work/cluster/data/results/study.json"

# A failing task: the second model is damaged, so the compare task fails; the merge must refuse
# and name it. Repaired, a resubmission runs the compare job only.
cp "$work/cluster/data/models/seeds/seed-2/full.pt" "$work/good.pt"
head -c 100 "$work/good.pt" >"$work/cluster/data/models/seeds/seed-2/full.pt"
rm "$work/cluster/build/study/tiny/command.txt" "$work/cluster/data/results/study.json"
study "$work/cluster" --slurm "$work/cluster/slurm" 2>"$work/submit2.err" >/dev/null || fail "resubmit"
grep -q "1 of 3 jobs to run on Slurm (1 compare)" "$work/submit2.err" || { cat "$work/submit2.err"; fail "only the compare job expected"; }
state=$(wait_job "$(cat "$work/cluster/slurm/compare.jobid")")
[ "$state" = FAILED ] || fail "the damaged compare task: $state"
merge=$(cat "$work/cluster/slurm/merge.jobid")
for _ in $(seq 1 120); do  # the controller marks the dependency at its next scheduling pass
  scontrol show job "$merge" | grep -q "Reason=DependencyNeverSatisfied" && break
  sleep 0.5
done
scontrol show job "$merge" | grep -q "JobState=PENDING Reason=DependencyNeverSatisfied" ||
  { scontrol show job "$merge"; fail "the merge should wait forever on its failed dependency"; }
scancel "$merge"
study "$work/cluster" --merge-only 2>"$work/merge.err" && fail "merge accepted a failed job"
grep -q "cannot merge, 1 job not done: compare/tiny (exit" "$work/merge.err" || { cat "$work/merge.err"; fail "the merge does not name the failed job"; }
[ ! -e "$work/cluster/data/results/study.json" ] || fail "partial study.json written"
cp "$work/good.pt" "$work/cluster/data/models/seeds/seed-2/full.pt"
study "$work/cluster" --slurm "$work/cluster/slurm" 2>"$work/submit3.err" >/dev/null || fail "resubmit after repair"
grep -q "1 of 3 jobs to run on Slurm (1 compare)" "$work/submit3.err" || { cat "$work/submit3.err"; fail "only the compare job expected"; }
state=$(wait_job "$(cat "$work/cluster/slurm/merge.jobid")")
[ "$state" = COMPLETED ] || fail "merge after repair: $state"
same_study "$work/cluster/data/results/study.json"
echo "ok: slurm tiny study"
