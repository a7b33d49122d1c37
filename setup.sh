#!/usr/bin/env bash
# Sets up text2reaction on a fresh Debian 12 machine: installs the Debian packages it needs, configures and builds
# (Release, into ./build), then runs the main job on the embedded defaults.
#
#   ./setup.sh              install, build, run the main job
#   ./setup.sh --no-run     install and build only
#   T2R_BUILD_DIR=dir ./setup.sh   build elsewhere
set -euo pipefail
cd "$(dirname "$0")"

build_dir=${T2R_BUILD_DIR:-build}
run_main=1
for arg in "$@"; do
  case "$arg" in
    --no-run) run_main=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config python3
  libboost-dev libboost-program-options-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  nlohmann-json3-dev libcurl4-openssl-dev libfmt-dev catch2 libbenchmark-dev
  libompl-dev
  pybind11-dev python3-dev python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup.sh: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs"

if [ "$run_main" -eq 1 ]; then
  ./scripts/main-job.sh "$build_dir"
fi
