#!/usr/bin/env bash
# Runs sacher_bench twice and writes two JSON files:
#   <prefix>_pinned.json    with the environment as it is (here OPENBLAS_CORETYPE=Haswell and
#                           OPENBLAS_L2_SIZE pin OpenBLAS to its AVX2 kernels),
#   <prefix>_unpinned.json  with both variables unset for that one command, so OpenBLAS picks
#                           the kernels of the processor (AVX-512 where it has them).
# Each run measures its own ceiling, so each ratio compares figures taken with the same kernels.
#   scripts/bench.sh [--build DIR] [--prefix PATH] [sacher_bench options, e.g. --quick]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build"
prefix="bench"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --prefix) prefix=$2; shift 2 ;;
    *) break ;;
  esac
done
bench="$build/bench/sacher_bench"
if [ ! -x "$bench" ]; then
  echo "bench.sh: $bench not found (build it: cmake --build $build --target sacher_bench)" >&2
  exit 1
fi
echo "== pinned run: OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset} OPENBLAS_L2_SIZE=${OPENBLAS_L2_SIZE:-unset}"
"$bench" --json "${prefix}_pinned.json" "$@"
echo
echo "== unpinned run: OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset"
env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$bench" --json "${prefix}_unpinned.json" "$@"
