#!/usr/bin/env bash
# Benchmark of a whole AGARD CT5 pitch cycle, mesh and operators included (issue target: a
# time-step-converged cycle in at most 13 s on one core and 7 s on two; SU2 8.1 takes 40 s and
# 21 s on its 5233-point mesh, 50 steps a cycle, 50 inner iterations a step). For each
# treatment (domain: cases/agard-ct5-domain, one mesh; relative: cases/agard-ct5, a mesh a
# step and the remap operators) at STEPS steps a cycle (default 36: the loop agrees with the
# 72- and 144-step ones, docs/unsteady.md), THREADS threads (default "1 2"): the wall time of
# the premeshing (plan, meshes, operators, from scratch) and of one cycle's solve from the
# freestream, and the inner cycles per step. Prints the processor's vector extension; writes
# BUILD/benchmarks/unsteady_ct5.csv (benchmark,case,metric,value,unit,threads,cells).
#   [CARTWHEEL_BUILD_DIR=DIR] benchmarks/unsteady_ct5.sh [STEPS] [THREADS]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
for exe in mesher remap solver; do
  [ -x "$build/bin/$exe" ] || { echo "build first: $build/bin/$exe is missing" >&2; exit 1; }
done
steps=${1:-36}
thread_counts=${2:-"1 2"}
work=$build/benchmarks/unsteady_ct5
mkdir -p "$work"
csv=$build/benchmarks/unsteady_ct5.csv
echo "benchmark,case,metric,value,unit,threads,cells" >"$csv.tmp"
grep -qw avx512f /proc/cpuinfo && simd=AVX-512 || { grep -qw avx2 /proc/cpuinfo && simd=AVX2 || simd=baseline; }
echo "unsteady_ct5: $simd, $steps steps a cycle, one cycle from the freestream"
now() { date +%s.%N; }

for threads in $thread_counts; do
  for treatment in domain relative; do
    src=agard-ct5
    [ $treatment = domain ] && src=agard-ct5-domain
    dir=$work/${treatment}_${steps}_t$threads
    rm -rf "$dir"
    mkdir -p "$dir"
    sed -e "s/^steps_per_cycle = 72 .*/steps_per_cycle = $steps/" -e "s/^oscillations = .*/oscillations = 1/" \
      "$top/cases/$src/case.toml" >"$dir/case.toml"
    printf 'CASE := case.toml\nOUT  := out\ninclude %s/cases/pipeline.mk\n' "$top" >"$dir/Makefile"
    start=$(now)
    make -C "$dir" out/summary.txt -j"$threads" THREADS=1 BIN="$build/bin" >"$dir/premesh.log" 2>&1 ||
      { echo "premeshing failed: $dir/premesh.log" >&2; exit 1; }
    premesh=$(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
    start=$(now)
    "$build/bin/solver" -q --threads "$threads" "$dir/case.toml" --plan "$dir/out/steps.mk" \
      -o "$dir/out/solve" >"$dir/solve.log" 2>&1 || { echo "solve failed: $dir/solve.log" >&2; exit 1; }
    solve=$(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
    cycles=$(awk -F, 'NR > 1 { n++; c += $3 } END { printf "%.1f", c / n }' "$dir/out/solve/steps.csv")
    cells=$(awk '/cells per mesh/ { print $4 }' "$dir/out/summary.txt")
    total=$(awk -v a="$premesh" -v b="$solve" 'BEGIN { printf "%.2f", a + b }')
    printf '  %-8s %d thread(s): premeshing %6.2f s, solve %7.2f s (%s inner cycles a step), a cycle %7.2f s\n' \
      "$treatment" "$threads" "$premesh" "$solve" "$cycles" "$total"
    {
      echo "unsteady_ct5,$treatment-$steps,premesh_seconds,$premesh,s,$threads,$cells"
      echo "unsteady_ct5,$treatment-$steps,solve_seconds_per_cycle,$solve,s,$threads,$cells"
      echo "unsteady_ct5,$treatment-$steps,inner_cycles_per_step,$cycles,cycles,$threads,$cells"
      echo "unsteady_ct5,$treatment-$steps,seconds_per_cycle,$total,s,$threads,$cells"
    } >>"$csv.tmp"
  done
done
mv "$csv.tmp" "$csv"
echo "table: $csv"
