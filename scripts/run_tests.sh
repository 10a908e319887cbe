#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs the whole test suite: every GoogleTest suite,
# the command-line and resume checks, the figure script tests and the Python package's pytest
# suite (tests/python, ctest python_package) through ctest, then the
# Slurm check on a single-node Slurm started on this machine (needs root; skipped with
# SACHER_SKIP_SLURM=1).
#   scripts/run_tests.sh [ctest options...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root/build"
start=$(date +%s)
ctest --output-on-failure -j "$(nproc)" "$@"
echo "ctest: $(( $(date +%s) - start )) s"
if [ "${SACHER_SKIP_SLURM:-0}" != 1 ]; then
  "$root/scripts/ci_slurm_test.sh" "$root/build"
fi
