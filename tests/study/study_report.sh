#!/usr/bin/env bash
# The rolling-missile study's report from its quick preset, built as a user builds it (make -C
# cases/rolling-missile report PRESET=quick), into BUILD/study/quick instead of the source
# tree; then tests/study/check_report.py checks every figure and table number.
#   [CARTWHEEL_BUILD_DIR=DIR] tests/study/study_report.sh [PRESET]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
preset=${1:-quick}
study=$build/study/$preset
for exe in mesher remap solver; do
  [ -x "$build/bin/$exe" ] || { echo "build first: $build/bin/$exe is missing" >&2; exit 1; }
done
start=$(date +%s)
make -C "$top/cases/rolling-missile" report PRESET="$preset" STUDY="$study" BIN="$build/bin" -j2
echo "study_report: the $preset study's report in $(($(date +%s) - start)) s: $study/report/report.md"
/usr/bin/python3 "$top/tests/study/check_report.py" "$study/report"
