#!/usr/bin/env bash
# End-to-end check of `sacher run --launcher slurm` on a private single-node Slurm:
#   1. starts Slurm (scripts/slurm_local.sh; stopped again on exit) and runs a 2-task array
#      job through sbatch as a preflight check;
#   2. runs experiments/smoke.yaml as a Slurm job array and waits for it (squeue);
#   3. checks that every trial's status.yaml says `state: done`;
#   4. runs the same experiment with the local launcher;
#   5. compares each trial's progress.csv between the two runs: every column except the
#      wall-time ones (name starting with `wall_time`) must be equal;
#   6. runs a trial that needs more than its 1-minute time limit: Slurm's warning signal stops
#      it with a checkpoint, the task requeues itself, and after at least two requeues the
#      trial ends with the rows of a local run.
#
#   scripts/ci_slurm_test.sh <build_dir>
#
# Environment: SACHER_CI_SLURM_TIMEOUT (seconds to wait for the array, default 1200),
# SACHER_CI_EXPERIMENT (default experiments/smoke.yaml), SACHER_CI_SET (space-separated key=value
# overrides passed to both runs as --set), SACHER_SLURMCTLD_PORT and
# SACHER_SLURMD_PORT (default 6827 and 6828, apart from slurm_local.sh's own defaults).
# Must run as root (Slurm's daemons run as root). Exits non-zero on any failure or difference.
set -euo pipefail
shopt -s nullglob

[[ $# -eq 1 ]] || {
  echo "usage: $0 <build_dir>" >&2
  exit 2
}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=$(realpath -m "$1")
sacher=$build_dir/experiments/sacher
experiment=${SACHER_CI_EXPERIMENT:-experiments/smoke.yaml}
timeout_s=${SACHER_CI_SLURM_TIMEOUT:-1200}
overrides=()
for kv in ${SACHER_CI_SET:-}; do overrides+=(--set "$kv"); done
export SACHER_SLURMCTLD_PORT=${SACHER_SLURMCTLD_PORT:-6827}
export SACHER_SLURMD_PORT=${SACHER_SLURMD_PORT:-6828}
cd "$repo"

say() { echo "ci_slurm: $*"; }
fail() {
  echo "ci_slurm: FAILED: $*" >&2
  exit 1
}

work=$(mktemp -d /tmp/sacher-ci-slurm.XXXXXX)
state_dir=$work/slurm-state
cleanup() {
  local rc=$?
  [[ -n ${requeue_local_pid:-} ]] && kill "$requeue_local_pid" 2>/dev/null || true
  "$repo/scripts/slurm_local.sh" stop "$state_dir" || true
  if ((rc == 0)); then
    rm -rf "$work"
  else
    echo "ci_slurm: files kept for inspection in $work" >&2
  fi
  exit "$rc"
}
trap cleanup EXIT

# --- 1. Slurm up, and a preflight array job -------------------------------------------------
"$repo/scripts/slurm_local.sh" start "$state_dir"
export SLURM_CONF=$state_dir/slurm.conf
mkdir -p "$work/preflight"
# shellcheck disable=SC2016 # the wrapped command expands inside the job
preflight_id=$(sbatch --parsable --array=0-1 --cpus-per-task=1 --mem=100M --time=2 \
  --output="$work/preflight/%a.out" --wait \
  --wrap 'echo "task $SLURM_ARRAY_TASK_ID on $(hostname)"; sleep 1') ||
  fail "the preflight array job did not run (see $state_dir/log)"
for task in 0 1; do
  grep -q "^task $task on " "$work/preflight/$task.out" ||
    fail "preflight array job $preflight_id: task $task left no output"
done
say "preflight array job $preflight_id: 2 tasks ran"

# --- 2. the experiment as a Slurm job array ----------------------------------------------------
[[ -x $sacher ]] || fail "$sacher: the sacher command is not built (build the 'sacher' target)"
slurm_run=$work/slurm_run
local_run=$work/local_run
say "sacher run $experiment ${overrides[*]} --launcher slurm --out $slurm_run"
"$sacher" run "$experiment" "${overrides[@]}" --launcher slurm --out "$slurm_run" ||
  fail "sacher run --launcher slurm exited with status $?"
[[ -s $slurm_run/slurm/job_id ]] || fail "$slurm_run/slurm/job_id: no job id written"
job_id=$(<"$slurm_run/slurm/job_id")
say "generated batch script ($slurm_run/slurm/job.sh):"
sed 's/^/    /' "$slurm_run/slurm/job.sh"

start=$SECONDS
last=""
while :; do
  if queue=$(squeue -h -r --jobs="$job_id" -o '%T' 2>"$work/squeue.err"); then
    [[ -z $queue ]] && break
    states=$(sort <<<"$queue" | uniq -c | awk '{printf "%s%s %s", sep, $1, $2; sep=", "}')
  elif grep -q "Invalid job id" "$work/squeue.err"; then
    break # finished and already purged from the controller's memory
  else
    states="squeue failed: $(head -n 1 "$work/squeue.err")"
  fi
  if [[ $states != "$last" ]] || (((SECONDS - start) % 60 < 5)); then
    say "job $job_id after $((SECONDS - start)) s: $states"
    last=$states
  fi
  if ((SECONDS - start > timeout_s)); then
    fail "job $job_id still in the queue after $timeout_s s ($states)"
  fi
  sleep 5
done
say "job $job_id left the queue after $((SECONDS - start)) s"

# --- 3. every trial done -------------------------------------------------------------------------
trial_list() { (cd "$1" && find . -mindepth 3 -maxdepth 3 -name status.yaml -printf '%h\n' | sed 's|^\./||' | sort); }
mapfile -t trials < <(trial_list "$slurm_run")
((${#trials[@]} > 0)) || fail "$slurm_run: no trial folders with a status.yaml"
failed=0
for trial in "${trials[@]}"; do
  if ! grep -Eq '^state:[[:space:]]*done[[:space:]]*$' "$slurm_run/$trial/status.yaml"; then
    echo "ci_slurm: trial $trial is not done:" >&2
    sed 's/^/    /' "$slurm_run/$trial/status.yaml" >&2
    failed=$((failed + 1))
  fi
done
logs=("$slurm_run/slurm/${job_id}"_*.out)
if ((failed > 0)) || ((${#logs[@]} != ${#trials[@]})); then
  for log in "${logs[@]}"; do
    [[ -e $log ]] || continue
    echo "---- $log (last 40 lines)" >&2
    tail -n 40 "$log" >&2
  done
  ((failed == 0)) || fail "$failed of ${#trials[@]} trials not done under Slurm"
  fail "${#trials[@]} trials but ${#logs[@]} Slurm task logs"
fi
say "all ${#trials[@]} trials done under Slurm"

# --- 4. the same experiment on the local launcher ---------------------------------------------
say "sacher run $experiment ${overrides[*]} --out $local_run"
"$sacher" run "$experiment" "${overrides[@]}" --out "$local_run" || fail "sacher run (local) exited with status $?"

# --- 5. compare progress.csv, wall-time columns aside ---------------------------------------
mapfile -t local_trials < <(trial_list "$local_run")
[[ "${trials[*]}" == "${local_trials[*]}" ]] ||
  fail "the runs have different trials: slurm {${trials[*]}} local {${local_trials[*]}}"

# progress.csv without the columns whose header starts with wall_time.
strip_wall_time() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i !~ /^wall_time/) }
           { line = ""; sep = ""
             for (i = 1; i <= NF; i++) if (keep[i]) { line = line sep $i; sep = "," }
             print line }' "$1"
}
differ=0
for trial in "${trials[@]}"; do
  a=$slurm_run/$trial/progress.csv
  b=$local_run/$trial/progress.csv
  for f in "$a" "$b"; do [[ -s $f ]] || fail "$f: missing or empty"; done
  rows=$(($(wc -l <"$a") - 1))
  if diff_text=$(diff <(strip_wall_time "$a") <(strip_wall_time "$b")); then
    say "$trial: progress.csv equal ($rows rows, wall_time columns aside)"
  else
    echo "ci_slurm: $trial: progress.csv differs (< slurm, > local):" >&2
    echo "$diff_text" | head -n 20 >&2
    differ=$((differ + 1))
  fi
done
((differ == 0)) || fail "$differ of ${#trials[@]} trials differ between the Slurm and the local run"
say "${#trials[@]} trials, Slurm and local progress.csv equal (wall_time columns aside)"

# --- 6. a time limit shorter than the trial: warning signal, checkpoint, requeue ---------------
# Slurm sends the warning signal at its first periodic check (every ~30 s) after the lead time,
# so one allocation trains for 20 to 50 s. The trial needs about 110 s on an idle 2026 EPYC core,
# which takes at least three allocations even at 50 s each: two requeues or more on any machine
# that is not faster than that one by half again.
cat >"$work/requeue.yaml" <<'YAML'
name: requeue
env: {name: uav}
algorithms:
  - name: sacher
    agent: {hidden: [256, 256], batch_size: 256}
seeds: [0]
train: {epochs: 48, episodes_per_epoch: 4, updates_per_episode: 100, random_steps: 400, learning_starts: 400,
        checkpoint_every: 4}
evaluation: {episodes: 10, test_episodes: 100}
report: {plots: false}
runner: {slurm: {time: "1", signal_lead: 40, max_requeues: 10}}
YAML
requeue_run=$work/requeue_slurm
"$sacher" run "$work/requeue.yaml" --launcher slurm --out "$requeue_run" || fail "sacher run (requeue) exited with status $?"
requeue_job=$(<"$requeue_run/slurm/job_id")
# The local reference run goes alongside on the second core (the job holds one CPU).
"$sacher" run "$work/requeue.yaml" --out "$work/requeue_local" >"$work/requeue_local.log" 2>&1 &
requeue_local_pid=$!
requeue_status=$requeue_run/sacher/seed_0/status.yaml
start=$SECONDS
empty_since=""
declare -A held_since=()  # task -> when the poll first saw it held after a requeue
while :; do
  # The trial's own status decides the end. An empty squeue answer alone does not: between a
  # requeue and the job's return to PENDING, or when squeue fails, the job can be missing from
  # it for a moment. Only a job absent for 30 s in a row counts as gone.
  grep -Eq '^state:[[:space:]]*(done|failed)' "$requeue_status" 2>/dev/null && break
  queue=$(squeue -h -r --jobs="$requeue_job" -o '%i %T %r' 2>/dev/null || true)
  if [[ -z $queue ]]; then
    empty_since=${empty_since:-$SECONDS}
    ((SECONDS - empty_since >= 30)) && break
  else
    empty_since=""
  fi
  # Slurm holds a requeued job about two minutes (reason BeginTime) before it may start again;
  # the test lifts the hold so that it runs in minutes. Nothing else is changed. It waits 3 s
  # first: the requeue revokes the job's credential on the node, and a start in the same second
  # gets a credential that counts as revoked too ("Job credential revoked": the job fails).
  while read -r task state reason; do
    [[ -n $task ]] || continue
    if [[ $state == PENDING && $reason == BeginTime ]]; then
      held_since[$task]=${held_since[$task]:-$SECONDS}
      ((SECONDS - held_since[$task] >= 3)) && scontrol update JobId="$task" StartTime=now >/dev/null 2>&1 || true
    else
      unset "held_since[$task]"
    fi
  done <<<"$queue"
  ((SECONDS - start > 900)) && fail "requeue job $requeue_job still queued after 900 s ($queue)"
  sleep 2
done
# A trial that has written `done` may still be finishing its batch script: wait for it to leave.
for _ in $(seq 60); do
  [[ -z $(squeue -h -r --jobs="$requeue_job" -o '%i' 2>/dev/null || true) ]] && break
  sleep 1
done
log=$requeue_run/slurm/${requeue_job}_0.out
requeue_fail() {
  echo "--- the task's log:" >&2
  tail -n 30 "$log" >&2
  echo "--- the trial's status.yaml:" >&2
  cat "$requeue_status" >&2 || true
  echo "--- slurmctld on job $requeue_job:" >&2
  grep -E "JobId=$requeue_job[^0-9]|JobId=${requeue_job}_|job_id=$requeue_job[^0-9]" "$state_dir/log/slurmctld.log" | tail -n 30 >&2 || true
  fail "$@"
}
requeues=$(grep -c "requeueing" "$log" || true)
grep -q "state: done" "$requeue_status" || requeue_fail "the time-limited trial did not finish through requeues"
((requeues >= 2)) || requeue_fail "the time-limited trial was requeued $requeues times, expected >= 2"
wait "$requeue_local_pid" || fail "the local requeue run failed (log: $work/requeue_local.log)"
diff <(strip_wall_time "$requeue_run/sacher/seed_0/progress.csv") <(strip_wall_time "$work/requeue_local/sacher/seed_0/progress.csv") >/dev/null ||
  fail "the requeued trial's progress.csv differs from the local run"
say "a trial with a 1-minute limit finished through $requeues requeues in $((SECONDS - start)) s, rows equal to the local run"
say "PASSED"
