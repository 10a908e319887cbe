#!/usr/bin/env bash
# The sacher command on bad input: each case a clear message naming the problem and a
# non-zero exit; an existing run folder is never overwritten without --resume or --force;
# a failing trial is reported as failed while the others finish.
#   tests/experiments/test_cli.sh <sacher binary>
set -u
sacher=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0

expect_error() {  # expect_error "<text the message must contain>" <args...>
  local want=$1; shift
  local out rc
  out=$("$sacher" "$@" 2>&1); rc=$?
  if [ "$rc" -eq 0 ] || ! grep -qF -- "$want" <<<"$out"; then
    echo "FAIL: sacher $* -> exit $rc, expected an error containing: $want"; echo "$out" | tail -3
    fails=$((fails + 1))
  else
    echo "ok: sacher $* -> exit $rc: $(grep -F -- "$want" <<<"$out" | head -1)"
  fi
}

cat > "$tmp/tiny.yaml" <<'YAML'
name: tiny
env: {name: point, max_steps: 10}
algorithms:
  - name: sac
    agent: {hidden: [16, 16], batch_size: 16}
  - name: ddpg
    agent: {hidden: [16, 16], batch_size: 16}
seeds: [0]
train: {epochs: 2, episodes_per_epoch: 2, updates_per_episode: 2, random_steps: 20, learning_starts: 20, checkpoint_every: 1}
evaluation: {episodes: 3}
report: {plots: false}
YAML
printf 'name: bad\nalgorithms: [\n' > "$tmp/malformed.yaml"

expect_error "no such experiment file" run "$tmp/missing.yaml"
expect_error "malformed YAML" run "$tmp/malformed.yaml"
expect_error "algorithms[0].preset: expected one of" run "$tmp/tiny.yaml" --set algorithms.0.preset=sacc
expect_error "train.epocs: unknown key" run "$tmp/tiny.yaml" --set train.epocs=3
expect_error "train.epochs: expected an integer, got 'many'" run "$tmp/tiny.yaml" --set train.epochs=many
expect_error "expected key.path=value" run "$tmp/tiny.yaml" --set train.epochs
expect_error "cannot create the folder" run "$tmp/tiny.yaml" --out /proc/sacher-not-here/run
expect_error "--dry-run prints the Slurm batch script only: it needs --launcher slurm" run "$tmp/tiny.yaml" --out "$tmp/dry_local" --dry-run
test ! -e "$tmp/dry_local" || { echo "a local --dry-run wrote $tmp/dry_local"; exit 1; }

"$sacher" run "$tmp/tiny.yaml" --out "$tmp/run" > "$tmp/first.log" 2>&1 || { echo "FAIL: tiny run"; cat "$tmp/first.log"; fails=$((fails + 1)); }
before=$(md5sum "$tmp/run/sac/seed_0/progress.csv")
expect_error "already holds a run: use --resume" run "$tmp/tiny.yaml" --out "$tmp/run"
[ "$before" = "$(md5sum "$tmp/run/sac/seed_0/progress.csv")" ] || { echo "FAIL: existing run changed"; fails=$((fails + 1)); }
expect_error "differs from" run "$tmp/tiny.yaml" --out "$tmp/run" --resume --set train.episodes_per_epoch=3
expect_error "only train.epochs may grow" run "$tmp/tiny.yaml" --out "$tmp/run" --resume --set train.epochs=1

# --resume with more epochs extends finished trials from their last checkpoint: the rows are
# those of a run that had the larger budget from the start (wall time aside).
drop_wall() { awk -F, 'NR==1 {for (i=1;i<=NF;i++) if ($i ~ /^wall_time/) skip[i]=1} {s=""; for (i=1;i<=NF;i++) if (!skip[i]) s=s (s==""?"":",") $i; print s}' "$1"; }
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/extended" > /dev/null 2>&1
ext_out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/extended" --resume --set train.epochs=4 2>&1)
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/straight" --set train.epochs=4 > /dev/null 2>&1
same=1
for t in sac ddpg; do
  [ "$(grep -c '^' "$tmp/extended/$t/seed_0/progress.csv")" -eq 5 ] || same=0
  [ "$(drop_wall "$tmp/extended/$t/seed_0/progress.csv")" = "$(drop_wall "$tmp/straight/$t/seed_0/progress.csv")" ] || same=0
done
if [ "$same" -eq 1 ] && grep -q "extending .* from 2 to 4 epochs" <<<"$ext_out" && grep -q "epochs: 4" "$tmp/extended/config.yaml"; then
  echo "ok: --resume --set train.epochs=4 extends a 2-epoch run to the rows of a straight 4-epoch run"
else
  echo "FAIL: extending a run"; echo "$ext_out" | tail -3; fails=$((fails + 1))
fi
# An extension may give the epochs to come a learning-rate schedule (a cool-down after finished
# trials): its rows are those of a straight run with that schedule, and they differ from the
# constant-rate rows where the scale falls. A schedule that would change the scale of an epoch
# already run is refused, also when only train.epochs grows under a saved decay.
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/cooled" > /dev/null 2>&1
cool_out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/cooled" --resume --set train.epochs=4 --set train.lr_decay_start=0.5 2>&1)
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/cooled_straight" --set train.epochs=4 --set train.lr_decay_start=0.5 > /dev/null 2>&1
same=1
for t in sac ddpg; do
  [ "$(drop_wall "$tmp/cooled/$t/seed_0/progress.csv")" = "$(drop_wall "$tmp/cooled_straight/$t/seed_0/progress.csv")" ] || same=0
  [ "$(drop_wall "$tmp/cooled/$t/seed_0/progress.csv" | sed -n 4p)" = "$(drop_wall "$tmp/straight/$t/seed_0/progress.csv" | sed -n 4p)" ] || same=0
  [ "$(drop_wall "$tmp/cooled/$t/seed_0/progress.csv" | sed -n 5p)" != "$(drop_wall "$tmp/straight/$t/seed_0/progress.csv" | sed -n 5p)" ] || same=0
done
# The schedule is logged: progress.csv's train_lr_scale column reads 1, 1, 1, 0.5.
lr_column() { awk -F, 'NR==1 {for (i=1;i<=NF;i++) if ($i=="train_lr_scale") c=i; next} {printf "%s ", $c}' "$1"; }
[ "$(lr_column "$tmp/cooled/sac/seed_0/progress.csv")" = "1 1 1 0.5 " ] || same=0
if [ "$same" -eq 1 ] && grep -q "extending .* from 2 to 4 epochs" <<<"$cool_out" && grep -q "lr_decay_start: 0.5" "$tmp/cooled/config.yaml"; then
  echo "ok: --resume --set train.epochs=4 --set train.lr_decay_start=0.5 decays the new epochs only, as a straight run with that schedule"
else
  echo "FAIL: extending a run with a learning-rate decay"; echo "$cool_out" | tail -3; fails=$((fails + 1))
fi
# A run stopped halfway (a 4-epoch plan of which 2 epochs ran) may give the epochs no trial has
# reached another schedule: they run as in a straight run with it.
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/halfway" > /dev/null 2>&1
sed -i 's/^  epochs: 2$/  epochs: 4/' "$tmp/halfway/config.yaml"
half_out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/halfway" --resume --set train.epochs=4 --set train.lr_decay_start=0.5 2>&1)
same=1
grep -q "^  epochs: 4$" "$tmp/halfway/config.yaml" || same=0
for t in sac ddpg; do
  [ "$(drop_wall "$tmp/halfway/$t/seed_0/progress.csv")" = "$(drop_wall "$tmp/cooled_straight/$t/seed_0/progress.csv")" ] || same=0
done
if [ "$same" -eq 1 ] && grep -q "the epochs not yet run take the new learning-rate schedule" <<<"$half_out"; then
  echo "ok: a 4-epoch run stopped after 2 epochs resumes with lr_decay_start=0.5, as a straight run with that schedule"
else
  echo "FAIL: a new schedule for the epochs a stopped run has not reached"; echo "$half_out" | tail -3; fails=$((fails + 1))
fi
expect_error "epoch 2 would have learning-rate scale 0.8333333333, but it ran with 1" run "$tmp/tiny.yaml" --out "$tmp/run" --resume --set train.epochs=4 --set train.lr_decay_start=0.1
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/decayed" --set train.lr_decay_start=0 > /dev/null 2>&1
expect_error "epoch 2 would have learning-rate scale 0.75, but it ran with 0.5" run "$tmp/tiny.yaml" --out "$tmp/decayed" --resume --set train.epochs=4 --set train.lr_decay_start=0
# A run folder written while agent.implementation existed ("fast", the update that is now the
# only one) resumes; any other value of it does not.
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/old_run" --set train.epochs=1 > /dev/null 2>&1
sed -i 's/device: cpu}/device: cpu, implementation: fast}/g' "$tmp/old_run/config.yaml"
if "$sacher" status "$tmp/old_run" > /dev/null 2>&1 && "$sacher" report "$tmp/old_run" --no-plots > /dev/null 2>&1; then
  echo "ok: status and report read a run folder with agent.implementation: fast"
else
  echo "FAIL: status/report of an old run folder"; "$sacher" report "$tmp/old_run" --no-plots 2>&1 | tail -2; fails=$((fails + 1))
fi
old_out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/old_run" --resume --set train.epochs=2 2>&1); old_rc=$?
if [ "$old_rc" -eq 0 ] && grep -q "extending" <<<"$old_out" && [ "$(grep -c '^' "$tmp/old_run/sac/seed_0/progress.csv")" -eq 3 ] \
   && ! grep -q "implementation" "$tmp/old_run/config.yaml"; then
  echo "ok: a run folder with agent.implementation: fast resumes and is rewritten without the key"
else
  echo "FAIL: old run folder (exit $old_rc)"; echo "$old_out" | tail -3; fails=$((fails + 1))
fi
sed -i 's/device: cpu}/device: cpu, implementation: reference}/g' "$tmp/old_run/config.yaml"
expect_error "does not read with this build of sacher" run "$tmp/tiny.yaml" --out "$tmp/old_run" --resume --set train.epochs=2
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/run" --force > /dev/null 2>&1 || { echo "FAIL: --force"; fails=$((fails + 1)); }

# --only runs the named algorithms' trials; the others wait, and a later --resume runs them to
# the rows of a run that had them from the start.
expect_error "--only sacc: $tmp/tiny.yaml has no algorithm of that label (its algorithms: sac, ddpg)" \
  run "$tmp/tiny.yaml" --out "$tmp/only_bad" --only sac,sacc
[ ! -e "$tmp/only_bad" ] || { echo "FAIL: a bad --only wrote $tmp/only_bad"; fails=$((fails + 1)); }
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/only" --only ddpg > /dev/null 2>&1
if grep -q "state: done" "$tmp/only/ddpg/seed_0/status.yaml" 2>/dev/null &&
   ! grep -q "state: done" "$tmp/only/sac/seed_0/status.yaml" 2>/dev/null &&
   "$sacher" run "$tmp/tiny.yaml" --out "$tmp/only" --resume > /dev/null 2>&1 &&
   cmp -s <(cut -d, -f1-3,5- "$tmp/only/sac/seed_0/progress.csv") <(cut -d, -f1-3,5- "$tmp/run/sac/seed_0/progress.csv"); then
  echo "ok: --only ddpg runs ddpg's trial alone; --resume then runs sac's to the rows of a full run"
else
  echo "FAIL: --only"; fails=$((fails + 1))
fi
# --seeds likewise, by seed: a bad one is named before anything is written.
expect_error "--seeds 7: $tmp/tiny.yaml has no trial of that seed (its seeds: 0)" \
  run "$tmp/tiny.yaml" --out "$tmp/seeds_bad" --seeds 0,7
[ ! -e "$tmp/seeds_bad" ] || { echo "FAIL: a bad --seeds wrote $tmp/seeds_bad"; fails=$((fails + 1)); }
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/seeds" --set seeds=[0,1] --seeds 1 > /dev/null 2>&1
if grep -q "state: done" "$tmp/seeds/sac/seed_1/status.yaml" 2>/dev/null &&
   grep -q "state: done" "$tmp/seeds/ddpg/seed_1/status.yaml" 2>/dev/null &&
   ! grep -q "state: done" "$tmp/seeds/sac/seed_0/status.yaml" 2>/dev/null; then
  echo "ok: --seeds 1 runs seed 1's trials alone"
else
  echo "FAIL: --seeds"; fails=$((fails + 1))
fi

# A trial whose checkpoint is corrupt fails with its error; the other one still runs.
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/broken" --set train.epochs=1 > /dev/null 2>&1
sed -i 's/epochs: 1$/epochs: 2/' "$tmp/broken/config.yaml"
for t in sac ddpg; do printf 'state: running\nepoch: 1\nepochs: 2\neval_success: 0\nwall_time_s: 0\neta_s: 0\nerror: ""\n' > "$tmp/broken/$t/seed_0/status.yaml"; done
echo "garbage" > "$tmp/broken/sac/seed_0/checkpoint/latest"
out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/broken" --resume --set train.epochs=2 2>&1); rc=$?
if [ "$rc" -ne 0 ] && grep -q "failed" "$tmp/broken/sac/seed_0/status.yaml" && grep -q "state: done" "$tmp/broken/ddpg/seed_0/status.yaml" \
   && grep -q "Failed trials" "$tmp/broken/summary.md"; then
  echo "ok: a failing trial is reported ($(grep error: "$tmp/broken/sac/seed_0/status.yaml" | head -c 150)) and the other finished"
else
  echo "FAIL: failed-trial handling (exit $rc)"; echo "$out" | tail -5; fails=$((fails + 1))
fi

# --out is a folder for every command that writes files: report, track and compare.
expect_folder() {  # expect_folder <what> <folder> <files...>
  local what=$1 dir=$2; shift 2
  for f in "$@"; do
    if [ ! -f "$dir/$f" ]; then echo "FAIL: $what: no $dir/$f"; fails=$((fails + 1)); return; fi
  done
  echo "ok: $what writes $* into its --out folder"
}
"$sacher" report "$tmp/run" --out "$tmp/report_out" --no-plots > /dev/null 2>&1
expect_folder "report --out" "$tmp/report_out" summary.csv summary.md best_policy.pt
"$sacher" compare "$tmp/run" "$tmp/broken" --out "$tmp/compare_out" --no-plots > "$tmp/compare.log" 2>&1
expect_folder "compare --out" "$tmp/compare_out" comparison.csv comparison.md
if [ "$(grep -c '^' "$tmp/compare_out/comparison.csv")" -eq 5 ] && grep -q "broken,ddpg,1," "$tmp/compare_out/comparison.csv"; then
  echo "ok: compare lists both runs' algorithms"
else
  echo "FAIL: compare table"; cat "$tmp/compare_out/comparison.csv"; fails=$((fails + 1))
fi
expect_error "not a run folder" compare "$tmp/run" "$tmp" --out "$tmp/compare_bad"
cat > "$tmp/uav.yaml" <<'YAML'
name: uav
env: {name: uav}
algorithms:
  - name: sacher
    agent: {hidden: [16, 16], batch_size: 16}
seeds: [0]
train: {epochs: 1, episodes_per_epoch: 1, updates_per_episode: 2, random_steps: 100, learning_starts: 100}
evaluation: {episodes: 30}
report: {plots: false}
YAML
"$sacher" run "$tmp/uav.yaml" --out "$tmp/uav" > /dev/null 2>&1
"$sacher" track "$tmp/uav/best_policy.pt" --out "$tmp/track_out" --no-plots > /dev/null 2>&1
expect_folder "track --out" "$tmp/track_out" tracking.csv tracking.md

# Random layouts with walls and a sensed feature set: a short run whose Fig. 3 data name each
# path's own map; the fixed-map policy flies random layouts, fed its state columns and the goal.
cat > "$tmp/layouts.yaml" <<'YAML'
name: layouts
env: {name: uav, layout: random, walls: true}
algorithms:
  - name: sacher
    agent: {hidden: [16, 16], batch_size: 16, input_features: range_sensor}
seeds: [0]
train: {epochs: 1, episodes_per_epoch: 2, updates_per_episode: 2, random_steps: 100, learning_starts: 100}
evaluation: {episodes: 10, validation_episodes: 20}
report: {plots: false, paths: 2}
YAML
"$sacher" run "$tmp/layouts.yaml" --out "$tmp/layouts" > /dev/null 2>&1
fixed_on_random=$("$sacher" eval "$tmp/uav/best_policy.pt" --episodes 20 --set env.layout=random 2>&1)
if head -1 "$tmp/layouts/obstacles.csv" | grep -q "^path,x,y,r$" \
   && [ "$(cut -d, -f1 "$tmp/layouts/obstacles.csv" | sort -u | wc -l)" -eq 3 ] \
   && grep -q "^sacher," "$tmp/layouts/summary.csv" && grep -q "clean success" <<<"$fixed_on_random"; then
  echo "ok: a random-layout run writes each path's map; a fixed-map policy flies random layouts"
else
  echo "FAIL: random layouts"; head -3 "$tmp/layouts/obstacles.csv"; echo "$fixed_on_random" | tail -3; fails=$((fails + 1))
fi

# eval: one row per episode, and on the UAV env the forced-collision line whose share matches
# the csv's collision_forced column.
out=$("$sacher" eval "$tmp/uav/best_policy.pt" --episodes 50 --episodes-csv "$tmp/episodes.csv" --paths-csv "$tmp/eval_paths.csv" 2>&1)
forced_rows=$(awk -F, 'NR > 1 && $9 == 1' "$tmp/episodes.csv" | wc -l)
if [ "$(grep -c '^' "$tmp/episodes.csv")" -eq 51 ] && head -1 "$tmp/episodes.csv" | grep -q "^episode,task_0,task_1,task_2,task_3,task_4,success,collision,collision_forced,length,return$" \
   && grep -q "collision forced from the start in $(awk -v n="$forced_rows" 'BEGIN { printf "%.2f", 2 * n }') % of the tasks" <<<"$out"; then
  echo "ok: eval --episodes-csv writes 50 episodes, $forced_rows with a forced collision, as eval prints"
else
  echo "FAIL: eval --episodes-csv ($forced_rows forced rows)"; echo "$out" | tail -4; head -3 "$tmp/episodes.csv"; fails=$((fails + 1))
fi
# eval --paths-csv: every step of each episode (the start and one row per step flown), with the
# episode's outcome as episodes.csv gives it.
expected_rows=$(awk -F, 'NR > 1 { n += $10 + 1 } END { print n }' "$tmp/episodes.csv")
outcomes=$(awk -F, 'NR > 1 { print $1 "," $7 "," $8 }' "$tmp/episodes.csv")
path_outcomes=$(awk -F, 'NR > 1 && $2 == 0 { print $1 "," $10 "," $11 }' "$tmp/eval_paths.csv")
if head -1 "$tmp/eval_paths.csv" | grep -q "^path,step,x,y,z,psi,goal_x,goal_y,goal_radius,success,collision$" \
   && [ "$(($(grep -c '^' "$tmp/eval_paths.csv") - 1))" -eq "$expected_rows" ] && [ "$outcomes" = "$path_outcomes" ]; then
  echo "ok: eval --paths-csv writes the $expected_rows states of the 50 episodes, outcomes as in episodes.csv"
else
  echo "FAIL: eval --paths-csv (expected $expected_rows rows)"; head -3 "$tmp/eval_paths.csv"; fails=$((fails + 1))
fi
# The report names the forced collisions among its fixed evaluation tasks, as eval counts them.
ev=$("$sacher" eval "$tmp/uav/best_policy.pt" --episodes 30 --seed 20220614 2>&1)
share=$(grep -o "collision forced from the start in [0-9.]* %" <<<"$ev" | grep -o "[0-9.]*")
count=$(awk -v p="$share" 'BEGIN { printf "%d", p * 30 / 100 + 0.5 }')
if [ "$count" -gt 0 ] && grep -q "On the fixed tasks a collision is forced in $count of 30" "$tmp/uav/summary.md" \
   && ! grep -q "collision is forced" "$tmp/run/summary.md"; then
  echo "ok: the UAV report names its $count forced collisions of 30 evaluation tasks; the point report none"
else
  echo "FAIL: forced collisions in summary.md ($count expected)"; head -4 "$tmp/uav/summary.md"; fails=$((fails + 1))
fi
out=$("$sacher" eval "$tmp/run/sac/seed_0/policy.pt" --episodes 5 2>&1)
if grep -q "success" <<<"$out" && ! grep -q "collision forced" <<<"$out"; then
  echo "ok: eval on an env that cannot tell prints no forced-collision line"
else
  echo "FAIL: eval on the point env"; echo "$out" | tail -3; fails=$((fails + 1))
fi

# The held-out test set: the trial's heldout.yaml is what `sacher eval --test-set` prints.
ev=$("$sacher" eval "$tmp/uav/sacher/seed_0/policy.pt" --test-set 2>&1)
held=$(awk '/^clean_success:/ {printf "%.1f", 100 * $2}' "$tmp/uav/sacher/seed_0/heldout.yaml")
if grep -q "on 1000 episodes (task seed 1" <<<"$ev" && grep -q "^clean success $held %" <<<"$ev" \
   && grep -q "held-out clean success IQM" "$tmp/uav/summary.md" && grep -q "| pursuit |" "$tmp/uav/summary.md"; then
  echo "ok: eval --test-set gives the trial's held-out clean success ($held %); the report has it and the reference controllers"
else
  echo "FAIL: held-out evaluation ($held %)"; echo "$ev" | tail -3; fails=$((fails + 1))
fi
# The test split: `sacher report --test-split` flies each final policy once on its own tasks
# (test_split.csv per trial, the report's test_split.csv and section), `eval --test-split` the same.
cp -r "$tmp/uav" "$tmp/uav_split"
sed -i 's/test_split_episodes: [0-9]*/test_split_episodes: 40/' "$tmp/uav_split/config.yaml" "$tmp"/uav_split/*/seed_*/config.yaml
"$sacher" report "$tmp/uav_split" --test-split --no-plots --no-tracking >/dev/null 2>&1
ev=$("$sacher" eval "$tmp/uav_split/sacher/seed_0/policy.pt" --test-split --episodes-csv "$tmp/split_eval.csv" 2>&1)
if [ "$(($(grep -c '^' "$tmp/uav_split/sacher/seed_0/test_split.csv") - 1))" -eq 40 ] \
   && grep -q "on 40 episodes (task seed 20261224" <<<"$ev" \
   && [ "$(cut -d, -f7- "$tmp/split_eval.csv" | tail -n +2 | cut -d, -f1-4 | md5sum)" = "$(cut -d, -f2-5 "$tmp/uav_split/sacher/seed_0/test_split.csv" | tail -n +2 | md5sum)" ] \
   && grep -q "^## Test split" "$tmp/uav_split/summary.md" && [ -f "$tmp/uav_split/test_split.csv" ] \
   && ! grep -q "^## Test split" "$tmp/uav/summary.md" && [ ! -f "$tmp/uav/test_split.csv" ]; then
  echo "ok: report --test-split flies the 40 test-split tasks once per policy, as eval --test-split; a report without it has no test split"
else
  echo "FAIL: the test split"; echo "$ev" | tail -3; head -3 "$tmp/uav_split/sacher/seed_0/test_split.csv"; fails=$((fails + 1))
fi
# --first N flies the set's first N tasks: the first N rows of the trial's file.
"$sacher" eval "$tmp/uav_split/sacher/seed_0/policy.pt" --test-split --first 12 --episodes-csv "$tmp/first_eval.csv" > /dev/null 2>&1
if [ "$(($(grep -c '^' "$tmp/first_eval.csv") - 1))" -eq 12 ] \
   && [ "$(cut -d, -f7- "$tmp/first_eval.csv" | tail -n +2 | cut -d, -f1-4 | md5sum)" = "$(cut -d, -f2-5 "$tmp/uav_split/sacher/seed_0/test_split.csv" | sed -n 2,13p | md5sum)" ]; then
  echo "ok: eval --test-split --first 12 repeats the first 12 rows of test_split.csv"
else
  echo "FAIL: eval --first"; head -3 "$tmp/first_eval.csv"; fails=$((fails + 1))
fi
expect_error "--first takes the first tasks of --test-set or --test-split" eval "$tmp/uav/sacher/seed_0/policy.pt" --first 5
# A held-out evaluation that fails marks the evaluation failed; the curve stands.
cp -r "$tmp/uav" "$tmp/uav_bad_policy"
rm "$tmp/uav_bad_policy/sacher/seed_0/heldout.yaml"
echo "not a policy" > "$tmp/uav_bad_policy/sacher/seed_0/policy.pt"
before=$(md5sum < "$tmp/uav_bad_policy/sacher/seed_0/progress.csv")
"$sacher" report "$tmp/uav_bad_policy" --no-plots --no-tracking > "$tmp/bad_policy.log" 2>&1
if grep -q "held-out evaluation failed" "$tmp/uav_bad_policy/summary.md" && grep -q "heldout_error" "$tmp/uav_bad_policy/sacher/seed_0/status.yaml" \
   && [ "$before" = "$(md5sum < "$tmp/uav_bad_policy/sacher/seed_0/progress.csv")" ]; then
  echo "ok: a failed held-out evaluation is reported, the curve kept"
else
  echo "FAIL: failed held-out evaluation"; tail -3 "$tmp/bad_policy.log"; fails=$((fails + 1))
fi

# Sweeps: one file, trials = algorithms x variants x seeds, each variant its own row.
cat > "$tmp/sweep.yaml" <<'YAML'
name: sweep
env: {name: point, max_steps: 10}
algorithms:
  - name: sac
    agent: {hidden: [16, 16], batch_size: 16}
  - name: ddpg
    agent: {hidden: [16, 16], batch_size: 16}
variants:
  - {label: alpha_0.01, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha: 0.01}}
  - grid: {agent.exploration_noise: [0.1, 0.3]}
    algorithms: [ddpg]
seeds: [0, 1]
train: {epochs: 2, episodes_per_epoch: 2, updates_per_episode: 2, random_steps: 20, learning_starts: 20, checkpoint_every: 1}
evaluation: {episodes: 3, validation_episodes: 20}
report: {plots: false}
YAML
out=$("$sacher" run "$tmp/sweep.yaml" --out "$tmp/sweep" 2>&1); rc=$?
st=$("$sacher" status "$tmp/sweep" 2>&1)
if [ "$rc" -eq 0 ] && [ -f "$tmp/sweep/ddpg+exploration_noise=0.3/seed_1/progress.csv" ] && grep -q "6 of 6 trials done" <<<"$st" \
   && grep -q "^| sac+alpha_0.01 | 2 |" "$tmp/sweep/summary.md" && grep -q "^| ddpg+exploration_noise=0.1 | ddpg+exploration_noise=0.3 |" "$tmp/sweep/summary.md" \
   && "$sacher" run "$tmp/sweep.yaml" --out "$tmp/sweep" --resume > /dev/null 2>&1; then
  echo "ok: a sweep file runs 3 variants x 2 seeds, each variant a row of the report; status and --resume read it"
else
  echo "FAIL: sweep (exit $rc)"; echo "$out" | tail -3; echo "$st" | tail -3; fails=$((fails + 1))
fi
"$sacher" run "$tmp/sweep.yaml" --out "$tmp/sweep_slurm" --launcher slurm --dry-run > "$tmp/sweep_slurm.txt" 2>&1
if grep -q "#SBATCH --array=0-5" "$tmp/sweep_slurm.txt"; then
  echo "ok: a sweep is one Slurm array of its 6 trials"
else
  echo "FAIL: sweep on Slurm"; tail -3 "$tmp/sweep_slurm.txt"; fails=$((fails + 1))
fi
expect_error "variants[0].grid: agent.exploration_noise: algorithm 'sac' (sac) has no such key" run "$tmp/sweep.yaml" \
  --set 'variants=[{grid: {agent.exploration_noise: [0.1]}}]' --out "$tmp/sweep_bad"
expect_error "algorithms[0].agent.policy_noise: algorithm sac has no key policy_noise (it is td3's)" \
  run "$tmp/tiny.yaml" --out "$tmp/key_sets" --set algorithms.0.agent.policy_noise=0.3

# Resume compares configs by meaning: a run folder whose config.yaml lacks the keys added since
# (here the held-out test set) and lists every algorithm's keys (as builds before the key sets
# did) resumes and is rewritten in this build's form.
"$sacher" run "$tmp/tiny.yaml" --out "$tmp/older" --set train.epochs=1 > /dev/null 2>&1
sed -i '/validation_episodes\|validation_seed\|test_split_episodes\|test_split_seed/d; s/device: cpu}/device: cpu, policy_noise: 0.2}/' "$tmp/older/config.yaml"
older_out=$("$sacher" run "$tmp/tiny.yaml" --out "$tmp/older" --resume --set train.epochs=2 2>&1); older_rc=$?
if [ "$older_rc" -eq 0 ] && grep -q "extending" <<<"$older_out" && grep -q "validation_episodes" "$tmp/older/config.yaml" \
   && [ "$(grep -c '^' "$tmp/older/sac/seed_0/progress.csv")" -eq 3 ]; then
  echo "ok: a config.yaml of an earlier build (no test-set keys, every algorithm's keys) resumes and extends"
else
  echo "FAIL: resume of an earlier build's run folder (exit $older_rc)"; echo "$older_out" | tail -3; fails=$((fails + 1))
fi

# A run folder written by the build of 158a90a (tests/experiments/data: every algorithm's keys,
# no test-set keys, the 17-column progress.csv, version-2 checkpoints) reports, shows status,
# resumes and extends with this build; its rows are those of a straight run of this build.
cp -r tests/experiments/data/run_158a90a "$tmp/run_158a90a"
ext=$("$sacher" run tests/experiments/data/run_158a90a.yaml --out "$tmp/run_158a90a" --resume --set train.epochs=4 2>&1); ext_rc=$?
"$sacher" run tests/experiments/data/run_158a90a.yaml --out "$tmp/straight_now" --set train.epochs=4 > /dev/null 2>&1
same=1
for t in sac ddpg; do
  [ "$(drop_wall "$tmp/run_158a90a/$t/seed_0/progress.csv" | cut -d, -f1-16)" = "$(drop_wall "$tmp/straight_now/$t/seed_0/progress.csv" | cut -d, -f1-16)" ] || same=0
  [ -f "$tmp/run_158a90a/$t/seed_0/heldout.yaml" ] || same=0
done
if [ "$ext_rc" -eq 0 ] && [ "$same" -eq 1 ] && grep -q "extending" <<<"$ext" && "$sacher" status "$tmp/run_158a90a" | grep -q "2 of 2 trials done"; then
  echo "ok: a run folder of 158a90a resumes, extends to 4 epochs with a straight run's rows and gets its held-out evaluation"
else
  echo "FAIL: resume of 158a90a's run folder (exit $ext_rc)"; echo "$ext" | tail -3; fails=$((fails + 1))
fi

[ "$fails" -eq 0 ] && echo "all CLI checks passed" || echo "$fails CLI checks failed"
[ "$fails" -eq 0 ]
