#!/usr/bin/env bash
# deploy/slurm/generate.sbatch on a real single-node Slurm (CI test).
#
#   RUBGEN=target/release/rubgen deploy/slurm/ci-test.sh
#
# On a Debian 12 machine, as root, without systemd: installs slurm-wlm and
# munge from Debian's packages (unless slurmctld, slurmd and munged are
# already there), starts munged, slurmctld and slurmd on a throwaway
# configuration in a temporary directory (one node: this machine), and then
#
#   1. generates a small rigid-ring recipe unsharded (the reference);
#   2. runs it as a 3-task job array of generate.sbatch plus a dependent
#      finalize job, and compares the result with the reference cell for
#      cell (deploy/slurm/compare_datasets.py);
#   3. runs the array again into another directory, requeues one task
#      (`scontrol requeue`) once its first chunk is finished, checks that the
#      requeued task resumed from its finished chunks, finalizes, and
#      compares again.
#
# Every wait has a timeout; any job that does not end COMPLETED, any
# difference, or a daemon that does not come up fails the test (exit 1)
# after printing the daemons' and the jobs' logs. The daemons are stopped
# on exit. Environment: RUBGEN (default target/release/rubgen),
# KEEP_TMP=1 to keep the temporary directory.
set -euo pipefail
cd "$(dirname "$0")/../.."
export PATH=$PATH:/usr/sbin:/sbin  # the daemons live there
ROOT=$PWD
SBATCH_SCRIPT=$ROOT/deploy/slurm/generate.sbatch
COMPARE=$ROOT/deploy/slurm/compare_datasets.py

RUBGEN=${RUBGEN:-target/release/rubgen}
case "$RUBGEN" in /*) ;; *) RUBGEN=$ROOT/$RUBGEN ;; esac
if [ ! -x "$RUBGEN" ]; then
  echo "ci-test: no rubgen binary at $RUBGEN (build it, or set RUBGEN)" >&2
  exit 1
fi
START=$SECONDS
log() { echo "ci-test [$(( SECONDS - START )) s]: $*"; }
# in_time DEADLINE: before DEADLINE and before END (set below).
in_time() { [ "$SECONDS" -lt "$1" ] && [ "$SECONDS" -lt "$END" ]; }

# --- packages ---------------------------------------------------------------
if command -v slurmctld >/dev/null && command -v slurmd >/dev/null &&
   command -v munged >/dev/null; then
  log "slurm-wlm and munge already installed"
else
  log "installing slurm-wlm and munge"
  timeout 300 apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive timeout 300 apt-get install -y -q \
    --no-install-recommends slurm-wlm munge >/dev/null
fi
slurmctld -V
# Every wait below has its own timeout, and all of them end at END: from
# here on the test gives up after 4 minutes whatever happens (it takes
# about one).
END=$(( SECONDS + 240 ))

# --- temporary directory, logs, cleanup -------------------------------------
T=$(mktemp -d "${TMPDIR:-/tmp}/rubgen-slurm-ci.XXXXXX")
mkdir -p "$T/state" "$T/spool" "$T/log" "$T/jobs"
MUNGED_PID="" CTLD_PID="" SLURMD_PID=""
JOBS=()

print_file() { # header, file
  echo "== $1 ($2)"
  if [ -f "$2" ]; then tail -n 200 "$2"; else echo "(missing)"; fi
}

print_job_logs() {
  local f
  for f in "$T"/jobs/*.out; do
    [ -e "$f" ] || continue
    print_file "job log $(basename "$f")" "$f"
  done
}

print_daemon_logs() {
  print_file "slurmctld log" "$T/log/slurmctld.log"
  print_file "slurmctld stdout/stderr" "$T/log/slurmctld.stdout"
  print_file "slurmd log" "$T/log/slurmd.log"
  print_file "slurmd stdout/stderr" "$T/log/slurmd.stdout"
  print_file "munged log" /var/log/munge/munged.log
  print_file "job completion log" "$T/log/jobcomp.log"
}

stop_pid() { # name, pid: SIGTERM, then SIGKILL after 10 s
  local name=$1 pid=$2 i
  [ -n "$pid" ] || return 0
  kill -0 "$pid" 2>/dev/null || return 0
  kill "$pid" 2>/dev/null || true
  for i in $(seq 1 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  echo "ci-test: $name ($pid) did not stop on SIGTERM; killing it" >&2
  kill -9 "$pid" 2>/dev/null || true
}

cleanup() {
  local rc=$?
  set +e
  if [ "$rc" -ne 0 ]; then
    echo "ci-test: FAILED (exit $rc); logs follow"
    if [ -n "$CTLD_PID" ] && kill -0 "$CTLD_PID" 2>/dev/null; then
      echo "== squeue"; timeout 10 squeue -a 2>&1
      local j
      for j in ${JOBS[@]+"${JOBS[@]}"}; do
        echo "== scontrol show job $j"; timeout 10 scontrol show job "$j" 2>&1
      done
    fi
    print_daemon_logs
    print_job_logs
  fi
  # Cancel what is left, so that slurmd's job steps end before slurmd does.
  if [ -n "$CTLD_PID" ] && kill -0 "$CTLD_PID" 2>/dev/null &&
     [ ${#JOBS[@]} -gt 0 ]; then
    timeout 10 scancel "${JOBS[@]}" 2>/dev/null
    local i
    for i in $(seq 1 30); do
      [ -z "$(timeout 10 squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  stop_pid slurmd "$SLURMD_PID"
  stop_pid slurmctld "$CTLD_PID"
  stop_pid munged "$MUNGED_PID"
  if [ "$rc" -eq 0 ] && [ -z "${KEEP_TMP:-}" ]; then
    rm -rf "$T"
  else
    echo "ci-test: temporary directory kept: $T"
  fi
  exit "$rc"
}
trap cleanup EXIT

fail() {
  echo "ci-test: $*" >&2
  exit 1
}

# --- munge ------------------------------------------------------------------
if munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
  log "munged already running"
else
  install -d -o munge -g munge -m 0755 /run/munge
  install -d -o munge -g munge -m 0700 /etc/munge /var/log/munge
  install -d -o munge -g munge -m 0711 /var/lib/munge
  if [ ! -s /etc/munge/munge.key ]; then
    log "creating a munge key"
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile=/etc/munge/munge.key
    elif command -v create-munge-key >/dev/null; then
      create-munge-key -f
    else
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none
    fi
  fi
  chown munge:munge /etc/munge/munge.key
  chmod 0400 /etc/munge/munge.key
  rm -f /run/munge/munged.pid
  # munged forks into the background and writes its PID file.
  runuser -u munge -- /usr/sbin/munged
  for i in $(seq 1 100); do
    [ -s /run/munge/munged.pid ] && break
    sleep 0.1
  done
  MUNGED_PID=$(cat /run/munge/munged.pid 2>/dev/null || true)
  [ -n "$MUNGED_PID" ] || fail "munged did not start"
  for i in $(seq 1 100); do
    munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && break
    sleep 0.1
  done
  munge -n </dev/null | unmunge >/dev/null || fail "munge credentials do not round-trip"
  log "munged started (pid $MUNGED_PID)"
fi

# --- slurm.conf -------------------------------------------------------------
HOST=$(hostname -s)
NCPU=$(nproc)
# slurmd -C prints this machine's RealMemory (MB); declare a little less, so
# that the node is not drained for having less memory than configured.
MEM_MB=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -n 1)
[ -n "$MEM_MB" ] || fail "slurmd -C did not report RealMemory"
NODE_MEM=$(( MEM_MB - MEM_MB / 20 - 64 ))
export SLURM_CONF=$T/slurm.conf
cat >"$SLURM_CONF" <<EOF
# Throwaway single-node configuration of deploy/slurm/ci-test.sh.
ClusterName=rubgenci
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/log/jobcomp.log
# Keep ended jobs visible to scontrol for the whole test.
MinJobAge=3600
KillWait=5
InactiveLimit=0
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$NCPU RealMemory=$NODE_MEM State=UNKNOWN
PartitionName=ci Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
log "slurm.conf: node $HOST, $NCPU CPUs, RealMemory $NODE_MEM MB (slurmd -C: $MEM_MB)"

# --- slurmctld, slurmd ------------------------------------------------------
slurmctld -D -f "$SLURM_CONF" >"$T/log/slurmctld.stdout" 2>&1 &
CTLD_PID=$!
slurmd -D -f "$SLURM_CONF" >"$T/log/slurmd.stdout" 2>&1 &
SLURMD_PID=$!
log "slurmctld (pid $CTLD_PID) and slurmd (pid $SLURMD_PID) started"

ready=""
for i in $(seq 1 60); do
  kill -0 "$CTLD_PID" 2>/dev/null || fail "slurmctld exited"
  kill -0 "$SLURMD_PID" 2>/dev/null || fail "slurmd exited"
  if timeout 5 scontrol ping 2>/dev/null | grep -q "is UP"; then
    state=$(timeout 5 sinfo -h -n "$HOST" -o %t 2>/dev/null || true)
    if [ "$state" = idle ]; then ready=1; break; fi
  fi
  sleep 0.5
done
[ -n "$ready" ] || fail "the controller or the node did not come up within 30 s (node state: ${state:-none})"
log "controller up, node $HOST idle"
sinfo

# --- the recipe ---------------------------------------------------------------
# Rigid ring only, 2.5 simulated s per scenario: about 50 scenarios per s per
# core. 1000 scenarios in 3 shards: shards of 333-334 scenarios cover 11
# chunks each (chunks are fixed global ranges of 32 indices, so the shard
# boundaries 333 and 666 fall inside chunks), a few seconds per task on one
# core: long enough for a requeue to land mid-shard.
RECIPE=slurm-ci
RECIPES=$T/recipes.toml
cat >"$RECIPES" <<'EOF'
[recipes.slurm-ci]
description = "1000 rigid-ring scenarios for the Slurm CI test (deploy/slurm/ci-test.sh)"
scenarios = 1000
seed = 2212
sampling = "latin-hypercube"
model = "rigid-ring"
splits = { train = 0.6, validation = 0.2, test = 0.2 }
balance = { strategy = "stratified-speed-unbalance", speed_bins = 3, unbalance_bins = 2 }

[recipes.slurm-ci.operation]
speed_hz = { dist = "uniform", min = 50.0, max = 110.0 }
unbalance_kgm = { dist = "log-uniform", min = 0.02, max = 0.3 }

[recipes.slurm-ci.contact]
friction_coefficient = { dist = "uniform", min = 0.01, max = 0.05 }
eccentricity_m = { dist = "choice", values = [0.0, 0.003] }

[recipes.slurm-ci.simulation]
settle_s = 1.5
record_s = 1.0
max_duration_s = 3.0

[recipes.slurm-ci.output]
windows_per_scenario = 2
window_s = 0.5

[recipes.slurm-ci.noise.disk]
white_snr_db = { dist = "uniform", min = 20.0, max = 40.0 }
EOF
SHARDS=3
REF=$T/ref
log "reference: $RECIPE unsharded"
timeout 120 "$RUBGEN" generate "$RECIPE" --recipes "$RECIPES" --out "$REF" \
  --threads "$NCPU" 2>&1 | sed 's/^/  /'
[ -f "$REF/manifest.json" ] || fail "the reference run wrote no manifest"

# --- job helpers --------------------------------------------------------------
# One "TASK STATE REASON" line per job record (an array job has one record per
# task, and one for the tasks not yet started); nothing, not an error, when
# scontrol does not answer (the callers' timeouts handle that).
job_states() {
  { timeout 10 scontrol -o show job "$1" 2>/dev/null |
      sed -n 's/.*ArrayTaskId=\([^ ]*\).*JobState=\([^ ]*\) Reason=\([^ ]*\).*/\1 \2 \3/p;
              t; s/.*JobState=\([^ ]*\) Reason=\([^ ]*\).*/- \1 \2/p'; } || true
}

# wait_done JOBID TIMEOUT_S: until every record of the job has ended; then
# fail unless every one is COMPLETED.
wait_done() {
  local id=$1 timeout_s=$2 deadline=$(( SECONDS + $2 )) states
  while :; do
    states=$(job_states "$id")
    if [ -n "$states" ] && ! echo "$states" |
        grep -Eqv ' (COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|SPECIAL_EXIT) '; then
      break
    fi
    if echo "$states" | grep -q ' DependencyNeverSatisfied'; then
      fail "job $id can never start (DependencyNeverSatisfied): $states"
    fi
    in_time "$deadline" || fail "job $id not done within $timeout_s s (or the test's time is up): $states"
    sleep 1
  done
  if echo "$states" | grep -v ' COMPLETED ' | grep -q .; then
    fail "job $id did not complete: $(echo "$states" | tr '\n' ';')"
  fi
  log "job $id: every task COMPLETED ($(echo "$states" | wc -l) record(s))"
}

# submit_array OUT: the array of generate tasks, echoes its job id.
submit_array() {
  RECIPE=$RECIPE RECIPES=$RECIPES OUT=$1 RUBGEN=$RUBGEN \
    sbatch --parsable --array=0-$(( SHARDS - 1 )) --cpus-per-task=1 --mem=512M \
      --time=00:10:00 --chdir="$T/jobs" --export=ALL "$SBATCH_SCRIPT"
}

# submit_finalize OUT ARRAY_JOBID: the finalize job, after the array.
submit_finalize() {
  RECIPE=$RECIPE RECIPES=$RECIPES OUT=$1 RUBGEN=$RUBGEN \
    sbatch --parsable --dependency=afterok:"$2" --array=0 --cpus-per-task=1 \
      --mem=512M --time=00:10:00 --chdir="$T/jobs" --export=ALL,STEP=finalize \
      "$SBATCH_SCRIPT"
}

show_logs_of() { # JOBID...: print the job logs of these jobs into the CI log
  local id f
  for id in "$@"; do
    for f in "$T"/jobs/rubgen-"$id"_*.out; do
      [ -e "$f" ] || continue
      echo "== $(basename "$f")"
      cat "$f"
    done
  done
}

# --- run 1: the array, then finalize --------------------------------------------
OUT1=$T/run1
jid1=$(submit_array "$OUT1")
JOBS+=("$jid1")
fin1=$(submit_finalize "$OUT1" "$jid1")
JOBS+=("$fin1")
log "run 1: array job $jid1 ($SHARDS tasks), finalize job $fin1 (afterok:$jid1)"
wait_done "$jid1" 120
wait_done "$fin1" 60
show_logs_of "$jid1" "$fin1"
echo "== run 1 against the unsharded reference"
python3 "$COMPARE" "$REF" "$OUT1" || fail "run 1 differs from the unsharded run"

# --- run 2: requeue one task after its first chunk ------------------------------
OUT2=$T/run2
K=0
WORK=$OUT2/.work/$(printf "shard-%05d-of-%05d" "$K" "$SHARDS")
jid2=$(submit_array "$OUT2")
JOBS+=("$jid2")
fin2=$(submit_finalize "$OUT2" "$jid2")
JOBS+=("$fin2")
log "run 2: array job $jid2, finalize job $fin2; requeue task $K after its first chunk"
deadline=$(( SECONDS + 60 ))
until compgen -G "$WORK/chunk-*.json" >/dev/null; do
  in_time "$deadline" || fail "task ${jid2}_$K finished no chunk within 60 s"
  sleep 0.1
done
chunks_before=$( (compgen -G "$WORK/chunk-*.json" || true) | wc -l)
# `Incomplete`: requeue only a task that is still running. A plain requeue
# would requeue a completed task too, which would find its shard complete
# and resume nothing; with `Incomplete` a task that finished before the
# requeue landed stays COMPLETED (and scontrol still exits 0), which the
# loop below detects.
timeout 10 scontrol requeue Incomplete "${jid2}_$K" ||
  fail "could not requeue task ${jid2}_$K"
log "requeued task ${jid2}_$K with $chunks_before finished chunk record(s)"
# A requeued job may start again only after its BeginTime, about 2 minutes
# later (the credential lifetime): once the task is pending again, bring its
# start forward (StartTime=now), until it runs.
deadline=$(( SECONDS + 90 )) last="" seen=""
while :; do
  read -r _ st reason < <(job_states "${jid2}_$K") || true
  [ "${st:-} ${reason:-}" = "$last" ] || log "task ${jid2}_$K: ${st:-no state} (${reason:-})"
  last="${st:-} ${reason:-}"
  case "${st:-}" in
    PENDING)
      seen=1
      if [ "$reason" = BeginTime ]; then
        timeout 10 scontrol update JobId="${jid2}_$K" StartTime=now || true
      fi ;;
    RUNNING) [ -z "$seen" ] || break ;;  # not the run before the requeue
    COMPLETED)
      [ -n "$seen" ] ||
        fail "task ${jid2}_$K had finished before the requeue landed: nothing to resume (make the shards bigger)"
      break ;;
    *) seen=1 ;;  # REQUEUED, COMPLETING, ...
  esac
  in_time "$deadline" || fail "requeued task ${jid2}_$K did not start again within 90 s"
  sleep 0.5
done
wait_done "$jid2" 180
# A requeue can leave the finalize job's afterok unsatisfiable (the
# task's first run did not end well); release it as docs/cluster.md,
# "Recovery", says, once every task has completed.
if job_states "$fin2" | grep -q 'DependencyNeverSatisfied'; then
  log "finalize job $fin2: dependency never satisfied after the requeue; releasing it"
  timeout 10 scontrol update JobId="$fin2" Dependency=""
fi
wait_done "$fin2" 60
show_logs_of "$jid2" "$fin2"
LOG2=$T/jobs/rubgen-${jid2}_$K.out
resumed=$(grep -E 'resumed: [0-9]+ of [0-9]+ chunks kept' "$LOG2" || true)
[ -n "$resumed" ] || fail "the log of requeued task ${jid2}_$K does not say it resumed"
kept=$(echo "$resumed" | sed -n 's/.*resumed: \([0-9]*\) of \([0-9]*\) chunks.*/\1 \2/p' | tail -n 1)
read -r kept_n of_n <<<"$kept"
if [ "$kept_n" -lt 1 ] || [ "$kept_n" -ge "$of_n" ]; then
  fail "requeued task ${jid2}_$K kept $kept_n of $of_n chunks: not a resume mid-shard"
fi
starts=$(grep -c "rubgen: recipe $RECIPE, shard $K/$SHARDS" "$LOG2" || true)
[ "$starts" -ge 2 ] || fail "the log of task ${jid2}_$K shows $starts start(s), not 2 (not appended?)"
log "requeued task ${jid2}_$K resumed: $kept_n of $of_n chunks kept"
echo "== run 2 (requeued task) against the unsharded reference"
python3 "$COMPARE" "$REF" "$OUT2" || fail "run 2 differs from the unsharded run"

log "passed: array + finalize, and a requeued task resumed, equal the unsharded run"
