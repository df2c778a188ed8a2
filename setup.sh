#!/usr/bin/env bash
# cartwheel set-up, the first README command:
#   1. installs every dependency with apt-get (Debian 12; as root, or with sudo),
#   2. configures and builds (Release) into build/,
#   3. runs the main job: `make -C cases/quickstart` (the RM-1 geometry, its mesh and steady
#      solve pieces) and `make -C cases/rm1-dither-coarse -j2`: an unsteady run, RM-1 rolling
#      with dithering canards on a coarse mesh, planned, meshed, remapped and solved over three
#      revolutions (a few minutes on 2 cores).
# Options: --deps-only (step 1 only), --no-deps (skip step 1), --no-run (skip step 3).
set -euo pipefail
cd "$(dirname "$0")"

deps=1 build=1 run=1
for arg in "$@"; do
  case "$arg" in
    --deps-only) build=0 run=0 ;;
    --no-deps) deps=0 ;;
    --no-run) run=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option $arg (see --help)" >&2; exit 2 ;;
  esac
done

# Every package the project needs, from Debian 12's archive. Keep in step with
# cmake/Dependencies.cmake (the libraries); python3 and matplotlib run the validation scripts'
# comparisons and plots (scripts/pitch-loops.py); python3-vtk9 and xvfb (with xauth, which
# xvfb-run needs) render the study's pictures headless (scripts/study/pictures.py). Never
# python3-paraview: in Debian 12 it conflicts with libvtk9-dev and removes it.
packages=(
  build-essential cmake ninja-build make git pkg-config ca-certificates
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libembree-dev libtbb-dev libvtk9-dev
  libcli11-dev libtomlplusplus-dev libspdlog-dev libfmt-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-vtk9 xvfb xauth
)

if [ "$deps" = 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    [ "$(id -u)" = 0 ] || sudo="sudo"
    echo "setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "setup.sh: all ${#packages[@]} packages already installed"
  fi
fi

if [ "$build" = 1 ]; then
  jobs=$(nproc)
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build --parallel "$jobs"
fi

if [ "$run" = 1 ]; then
  make -C cases/quickstart
  make -C cases/rm1-dither-coarse -j2
  echo "setup.sh: done. Run the tests with ./test.sh; open cases/quickstart/out/*.vtp and"
  echo "  cases/rm1-dither-coarse/out/solve/surface.pvd (the rolling airframe) in ParaView."
fi
