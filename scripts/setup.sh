#!/usr/bin/env bash
# Installs the Debian 12 packages sacher needs (only those missing), then configures and
# builds. Safe to run again: with everything present it installs nothing and rebuilds only
# what changed (ccache keeps torch translation units cheap).
#
#   scripts/setup.sh [--build-dir DIR] [--no-build] [--jobs N]
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$root/build"
do_build=1
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --no-build) do_build=0; shift ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

packages=(
  g++ cmake ninja-build ccache pkg-config git
  libtorch-dev libeigen3-dev libyaml-cpp-dev libspdlog-dev libcli11-dev libgtest-dev
  libopenblas0-pthread   # without it LibTorch uses the reference BLAS (~13x slower here)
  python3 python3-torch python3-numpy python3-matplotlib python3-yaml
  python3-dev pybind11-dev python3-pybind11 python3-pytest   # the Python package and its tests
  protobuf-compiler      # protoc --decode_raw checks the TensorBoard event files in the tests
  clang-format           # scripts/check_format.sh: the sources keep .clang-format's layout
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# LibTorch must resolve libblas.so.3 to OpenBLAS, not the reference BLAS.
blas=$(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3 2>/dev/null || true)
case "$blas" in
  *openblas*) ;;
  *) echo "setup: warning: libblas.so.3 is $blas, not OpenBLAS; updates will be much slower" >&2 ;;
esac

[ "$do_build" -eq 1 ] || exit 0
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# Paths below the checkout hash relative to it, so clones at other paths share the cache.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
# Torch translation units need ~1 GB each to compile: cap parallel jobs by memory too.
mem_jobs=$(( $(awk '/MemAvailable/ {print int($2 / 1500000)}' /proc/meminfo) ))
[ "$mem_jobs" -ge 1 ] || mem_jobs=1
[ "$jobs" -le "$mem_jobs" ] || jobs=$mem_jobs
cmake --build "$build_dir" -j "$jobs"
echo "setup: built in $build_dir"
