#!/usr/bin/env bash
# Kill torture on the smoke experiment: run it straight through once; then run it again and
# kill it at many moments - SIGKILL at random times, SIGKILL from inside at named failpoints
# (a checkpoint's commit, between the last checkpoint and its policy.pt, between heldout.csv and
# heldout.yaml, between a trial's last epoch and its `done`, inside the report;
# core/failpoint.h) and SIGTERM (a graceful stop) - resuming with --resume after each. After
# every kill `sacher status` must show no trial as running; at the end every trial's
# progress.csv (wall time aside) and heldout.csv must equal the straight run's, the report must
# list every trial done, and no half-written checkpoint may be left.
#   scripts/ci_kill_test.sh <sacher binary> [kills]
set -euo pipefail
sacher=$1
kills=${2:-24}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exp="$root/experiments/smoke.yaml"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
set_args=(--set report.plots=false --set tracking.enabled=false --set train.epochs=100)
say() { echo "kill_test: $*"; }

"$sacher" run "$exp" --out "$tmp/straight" "${set_args[@]}" > "$tmp/straight.log" 2>&1
run_dir="$tmp/tortured"

# The kill moments, spread over the run by its progress (not by the clock, which depends on the
# machine): a kill when the run has written 3-8 more epoch rows than ever before plus up to
# 0.4 s, a graceful SIGTERM every fifth, checkpoint commits among them; then the failpoints of
# a trial's and the run's end, which the run reaches only after the others.
RANDOM=7
moments=()
while [ "${#moments[@]}" -lt $((kills - 4)) ]; do
  case $(( ${#moments[@]} % 7 )) in
    4) moments+=("term:$(( RANDOM % 6 + 3 ))") ;;
    6) moments+=("checkpoint_commit:$(( RANDOM % 3 + 1 ))") ;;
    *) moments+=("time:$(( RANDOM % 6 + 3 ))") ;;
  esac
done
moments+=(final_export:1 heldout_write:1 trial_end:1 report_write:1)
rows() { cat "$run_dir"/*/seed_*/progress.csv 2>/dev/null | grep -vc '^epoch' || true; }
most=0

first=1
n=0
for moment in "${moments[@]}"; do
  n=$((n + 1))
  resume=(--resume)
  [ "$first" -eq 1 ] && resume=()
  first=0
  kind=${moment%%:*}
  arg=${moment#*:}
  case "$kind" in
    time|term)
      "$sacher" run "$exp" --out "$run_dir" "${resume[@]}" "${set_args[@]}" > "$tmp/run_$n.log" 2>&1 &
      pid=$!
      target=$((most + arg))
      for _ in $(seq 1 600); do
        [ "$(rows)" -ge "$target" ] && break
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.05
      done
      sleep "0.$(( RANDOM % 4 ))"
      if [ "$kind" = time ]; then kill -9 "$pid" 2>/dev/null || true; else kill -TERM "$pid" 2>/dev/null || true; fi
      wait "$pid" 2>/dev/null || true ;;
    *)
      SACHER_FAILPOINT="$moment" "$sacher" run "$exp" --out "$run_dir" "${resume[@]}" "${set_args[@]}" \
        > "$tmp/run_$n.log" 2>&1 || true ;;
  esac
  # The trials die with their runner (a killed runner's children get SIGKILL): none may still
  # show as running.
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    st=$("$sacher" status "$run_dir" 2>&1 || true)
    grep -q " running " <<<"$st" || break
    sleep 0.2
  done
  if grep -q " running " <<<"$st"; then
    say "FAILED: after kill $n ($moment) a trial still shows as running:"; echo "$st"; exit 1
  fi
  epochs=$(rows)
  [ "$epochs" -gt "$most" ] && most=$epochs
  say "kill $n ($moment): $epochs epoch rows, $(grep -c ' done ' <<<"$st" || true) trials done"
done

"$sacher" run "$exp" --out "$run_dir" --resume "${set_args[@]}" > "$tmp/final.log" 2>&1 || {
  say "FAILED: the last --resume"; tail -5 "$tmp/final.log"; exit 1; }

status=0
drop_wall() { awk -F, 'NR==1 {for (i=1;i<=NF;i++) if ($i ~ /^wall_time/) skip[i]=1} {s=""; for (i=1;i<=NF;i++) if (!skip[i]) s=s (s==""?"":",") $i; print s}' "$1"; }
for csv in "$tmp"/straight/*/seed_*/progress.csv; do
  trial=${csv#"$tmp/straight/"}
  trial=${trial%/progress.csv}
  if ! diff <(drop_wall "$csv") <(drop_wall "$run_dir/$trial/progress.csv") > /dev/null; then
    say "FAILED: $trial: progress.csv differs from the straight run"; status=1
  fi
  if ! cmp -s "$tmp/straight/$trial/heldout.csv" "$run_dir/$trial/heldout.csv"; then
    say "FAILED: $trial: heldout.csv differs from the straight run"; status=1
  fi
  grep -q "state: done" "$run_dir/$trial/status.yaml" || { say "FAILED: $trial not done"; status=1; }
done
if compgen -G "$run_dir/*/seed_*/checkpoint/*.tmp" > /dev/null; then
  say "FAILED: half-written checkpoint folders left: $(ls -d "$run_dir"/*/seed_*/checkpoint/*.tmp)"; status=1
fi
for f in summary.md summary.csv reference.csv improvement.csv profile.csv; do
  [ -f "$run_dir/$f" ] || { say "FAILED: the report has no $f"; status=1; }
done
if [ "$(grep -cE '^\| [a-z]+/seed_0 \| done \|' "$run_dir/summary.md")" -ne 3 ]; then
  say "FAILED: summary.md does not list the three trials done"; status=1
fi
[ "$status" -eq 0 ] && say "ok: ${#moments[@]} kills, every resume ends with the straight run's rows and a complete report"
exit "$status"
