#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs an experiment to the end: training, report,
# figures, best policy and tracking stage.
#   scripts/run_experiment.sh [experiment.yaml] [sacher run options...]
#   scripts/run_experiment.sh experiments/smoke.yaml --out runs/smoke --force
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
experiment=${1:-experiments/reduced.yaml}
[ $# -gt 0 ] && shift
"$root/scripts/setup.sh"
cd "$root"
exec "$root/build/experiments/sacher" run "$experiment" "$@"
