#!/usr/bin/env bash
# cartwheel tests, the second README command: builds if needed, then runs the test suite with
# ctest, every label except `slow` (full-size studies). Extra arguments go to ctest, e.g.
#   ./test.sh -L unit        only the unit tests
#   ./test.sh --all          everything, slow studies included
set -euo pipefail
cd "$(dirname "$0")"

select=(-LE slow)
args=()
for arg in "$@"; do
  if [ "$arg" = "--all" ]; then select=(); else args+=("$arg"); fi
done

[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" "${select[@]}" "${args[@]}"
