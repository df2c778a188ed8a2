#!/usr/bin/env bash
# Benchmark of the premeshed pipeline on RM-1 with dither schedule 1 at 1 deg of roll per step
# (cases/rm1-dither: 360 steps, the quickstart's resolution): the number of unique meshes, the
# precompute wall time (every unique mesh, and every operator once remap is built) with
# make -j1 (one process, all cores as threads) against make -j2 (two processes, one thread
# each on 2 cores; target: at least 1.8x faster), and -j1 with one thread (process-level
# scaling alone), and the bytes stored per step. Prints the figures and writes
# BUILD/benchmarks/premesh_rm1.csv (benchmark,case,metric,value,unit,threads,cells).
# BUILD is build/ unless CARTWHEEL_BUILD_DIR names another; CASE (default rm1-dither) may be
# rm1-dither-coarse for a quick check of the script; SKIP_J1T1=1 leaves out the third run.
#   [CARTWHEEL_BUILD_DIR=DIR] benchmarks/premesh_rm1.sh [CASE]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
bin=$build/bin
for p in mesher remap; do [ -x "$bin/$p" ] || { echo "build first: $bin/$p is missing" >&2; exit 1; }; done
case_name=${1:-rm1-dither}
work=$build/benchmarks/premesh_rm1
dir=$work/cases/$case_name
rm -rf "$work/cases"
mkdir -p "$work/cases"
cp "$top/cases/pipeline.mk" "$top/cases/pipeline-summary.sh" "$work/cases/"
cp -r "$top/cases/$case_name" "$work/cases/"
rm -rf "$dir/out"
csv=$build/benchmarks/premesh_rm1.csv
cores=$(nproc)

mk() { make -C "$dir" BIN="$bin" "$@"; }
var() { sed -n "s/^$1 := //p" "$dir/out/steps.mk"; }
fresh() { rm -rf "$dir/out/meshes" "$dir/out/operators" "$dir/out/logs" "$dir/out/summary.txt"; }
seconds() { local t0 t1; t0=$(date +%s.%N); mk -s "$@" >/dev/null || return 1; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'; }

mk -s plan >/dev/null
steps=$(var PLAN_STEPS)
unique=$(var PLAN_UNIQUE_MESHES)
operators=$(var PLAN_OPERATOR_COUNT)

# Is remap built? Probe it on two meshes of the coarse case (a few seconds).
probe=$work/probe
mkdir -p "$probe"
"$bin/mesher" -q "$top/cases/rm1-dither-coarse/case.toml" --step 0 -o "$probe/a.cwm"
"$bin/mesher" -q "$top/cases/rm1-dither-coarse/case.toml" --step 6 -o "$probe/b.cwm"
status=0
"$bin/remap" -q "$probe/a.cwm" "$probe/b.cwm" -o "$probe/op.cwo" >/dev/null 2>&1 || status=$?
if [ "$status" -eq 0 ]; then
  targets=all; what="meshes and operators"
elif [ "$status" -eq 3 ]; then
  targets=meshes; what="meshes only (remap not built yet)"
else
  echo "remap failed on the probe (status $status)" >&2; exit 1
fi

echo "premeshed pipeline, $case_name: $steps steps, $unique unique meshes, $operators operators"
echo "precompute = $what, on $cores cores (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
fresh; t_j1=$(seconds -j1 "$targets")
fresh; t_j2=$(seconds -j2 "$targets")
t_j1t1=""
if [ "${SKIP_J1T1:-0}" != 1 ]; then
  fresh; t_j1t1=$(seconds -j1 THREADS=1 "$targets")
fi
mk -s "$targets" >/dev/null # the -j1 THREADS=1 run (or the -j2 one) left everything in place
mk -s summary >"$work/summary.txt"
bytes=$(sed -n 's/^  bytes per step *\([0-9]*\).*/\1/p' "$work/summary.txt")
cells=$(sed -n 's/^  cells per mesh *\([0-9]*\).*/\1/p' "$work/summary.txt")
speedup=$(awk -v a="$t_j1" -v b="$t_j2" 'BEGIN { printf "%.2f", a / b }')

printf '  make -j1 (%d threads)    %8.2f s\n' "$cores" "$t_j1"
printf '  make -j2 (%d thread each) %7.2f s   speed-up %.2f (target 1.8)\n' "$(( cores / 2 > 0 ? cores / 2 : 1 ))" "$t_j2" "$speedup"
[ -z "$t_j1t1" ] || printf '  make -j1 (1 thread)      %8.2f s   -j2 speed-up over it %.2f\n' "$t_j1t1" "$(awk -v a="$t_j1t1" -v b="$t_j2" 'BEGIN { printf "%.2f", a / b }')"
sed 's/^/  /' "$work/summary.txt"
{
  echo "benchmark,case,metric,value,unit,threads,cells"
  echo "premesh_rm1,$case_name,steps,$steps,count,,$cells"
  echo "premesh_rm1,$case_name,unique_meshes,$unique,count,,$cells"
  echo "premesh_rm1,$case_name,operators,$operators,count,,$cells"
  echo "premesh_rm1,$case_name,wall_time_make_j1,$t_j1,s,$cores,$cells"
  echo "premesh_rm1,$case_name,wall_time_make_j2,$t_j2,s,$cores,$cells"
  echo "premesh_rm1,$case_name,speedup_j2_over_j1,$speedup,ratio,$cores,$cells"
  [ -z "$t_j1t1" ] || echo "premesh_rm1,$case_name,wall_time_make_j1_one_thread,$t_j1t1,s,1,$cells"
  echo "premesh_rm1,$case_name,bytes_per_step,$bytes,bytes,,$cells"
} > "$csv.tmp"
mv "$csv.tmp" "$csv"
echo "wrote $csv"
