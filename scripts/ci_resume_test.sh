#!/usr/bin/env bash
# Resume check on the smoke experiment: run it straight through; run it again, SIGKILL the
# whole experiment after the first checkpoints, restart with --resume; every trial's
# progress.csv must equal the straight run's in every column but wall time.
#   scripts/ci_resume_test.sh <sacher binary>
set -euo pipefail
sacher=$1
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exp="$root/experiments/smoke.yaml"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Figures and tracking are not what this checks; they stay on in the main smoke run.
set_args=(--set report.plots=false --set tracking.enabled=false)

echo "== straight run"
"$sacher" run "$exp" --out "$tmp/straight" "${set_args[@]}" > "$tmp/straight.log" 2>&1

echo "== run killed with SIGKILL after the first checkpoint"
"$sacher" run "$exp" --out "$tmp/resumed" "${set_args[@]}" > "$tmp/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  if compgen -G "$tmp/resumed/*/seed_*/checkpoint/latest" > /dev/null; then break; fi
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
rows=$(cat "$tmp"/resumed/*/seed_*/progress.csv 2>/dev/null | grep -vc '^epoch' || true)
echo "killed with $rows epoch rows written"

echo "== --resume"
"$sacher" run "$exp" --out "$tmp/resumed" --resume "${set_args[@]}" > "$tmp/resume.log" 2>&1
grep -h "resumed from" "$tmp"/resumed/*/seed_*/train.log || echo "(no trial had a checkpoint yet)"

status=0
for csv in "$tmp"/straight/*/seed_*/progress.csv; do
  trial=${csv#"$tmp/straight/"}
  other="$tmp/resumed/$trial"
  drop_wall() { awk -F, 'NR==1 {for (i=1;i<=NF;i++) if ($i ~ /^wall_time/) skip[i]=1} {s=""; for (i=1;i<=NF;i++) if (!skip[i]) s=s (s==""?"":",") $i; print s}' "$1"; }
  if diff <(drop_wall "$csv") <(drop_wall "$other") > "$tmp/diff.txt"; then
    echo "equal: $trial ($(($(wc -l < "$csv") - 1)) rows)"
  else
    echo "DIFFERENT: $trial"; cat "$tmp/diff.txt"; status=1
  fi
done
[ "$status" -eq 0 ] && echo "resume check passed" || echo "resume check FAILED"
exit "$status"
