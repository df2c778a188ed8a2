#!/usr/bin/env bash
# cartwheel against the open peer (issue: SU2 8.1, implicit JST with 3 multigrid levels, on its
# 5233-point NACA 0012 tutorial mesh at M 0.8, alpha 1.25 deg, measured on this machine: 8
# orders in 150 iterations, 6.6 s on one core and 3.9 s on two, CL 0.3285, CD 0.0215; the
# target is a CL at least as close to 0.35 with the residual down 6 orders, mesh generation
# included, in under a fifth of SU2's time: 1.3 s on one core, 0.8 s on two).
# Runs mesher + solver on tests/data/solver/naca0012_m08.toml (the multigrid test's case: 5.5k cells,
# wall cells of 1/128 chord) REPEAT times per thread count (default 3), prints the medians and
# writes BUILD/benchmarks/naca0012_su2.csv (benchmark,case,metric,value,unit,threads,cells).
# Two smoothers: the default (5 Runge-Kutta stages, CFL 2 in 2D, 2 steps on the coarsest level)
# and "rk3", set in the case file (docs/solver.md): 3 stages (rk_coefficients = [0.1918, 0.4929,
# 1]: 7 fine-level residual evaluations a W-cycle instead of 11) at CFL 3 (3.5 converges too, 4
# stalls), with 10 steps on the 109-cell coarsest level (77 W-cycles instead of 111 with 2; the
# 5 stages gain fewer cycles, 137 -> 124 with 8 steps, than the steps cost).
#   [CARTWHEEL_BUILD_DIR=DIR] benchmarks/naca0012_su2.sh [REPEAT]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
mesher=$build/bin/mesher
solver=$build/bin/solver
for exe in "$mesher" "$solver"; do [ -x "$exe" ] || { echo "build first: $exe is missing" >&2; exit 1; }; done
repeat=${1:-3}
work=$build/benchmarks/naca0012_su2
mkdir -p "$work"
csv=$build/benchmarks/naca0012_su2.csv
# The case of the multigrid test, with the VTK output off (only loads and convergence count).
{ cat "$top/tests/data/solver/naca0012_m08.toml"; printf '[output]\nvtk_volume = false\nvtk_surface = false\n'; } \
  > "$work/default.toml"
{ cat "$work/default.toml"; printf '[solver]\ncfl = 3\nrk_coefficients = [0.1918, 0.4929, 1.0]\ncoarsest_smoothing = 10\n'; } \
  > "$work/rk3.toml"
echo "benchmark,case,metric,value,unit,threads,cells" > "$csv.tmp"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
now() { date +%s.%N; }

for smoother in default rk3; do
for threads in 1 2; do
  totals=() meshes=() solves=()
  for _ in $(seq "$repeat"); do
    t0=$(now)
    "$mesher" "$work/$smoother.toml" -o "$work/naca.cwm" --threads "$threads" -q --multigrid-levels 8
    t1=$(now)
    log=$("$solver" "$work/$smoother.toml" --mesh "$work/naca.cwm" -o "$work/out" --threads "$threads" 2>&1)
    t2=$(now)
    meshes+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    solves+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')")
    totals+=("$(awk -v a="$t0" -v b="$t2" 'BEGIN {print b - a}')")
  done
  cells=$(sed -n 's/.*solver: \([0-9]*\) cells,.*/\1/p' <<<"$log")
  cycles=$(sed -n 's/.*steady: \([0-9]*\) cycles.*/\1/p' <<<"$log")
  orders=$(sed -n 's/.*residual down \([0-9.]*\) orders.*/\1/p' <<<"$log")
  cl=$(sed -n 's/.*loads:.*CL \([-0-9.]*\).*/\1/p' <<<"$log")
  cd=$(sed -n 's/.*loads:.*CD \([-0-9.]*\).*/\1/p' <<<"$log")
  m=$(printf '%s\n' "${meshes[@]}" | median)
  s=$(printf '%s\n' "${solves[@]}" | median)
  t=$(printf '%s\n' "${totals[@]}" | median)
  su2=$([ "$threads" = 1 ] && echo 6.6 || echo 3.9)
  printf '%-7s threads %d: %d cells, mesh %.2f s + solve %.2f s = %.2f s (SU2 %.1f s, ratio %.2f; target %.2f s); %s cycles, %s orders; CL %s (SU2 0.3285, ref 0.35), CD %s\n' \
    "$smoother" "$threads" "$cells" "$m" "$s" "$t" "$su2" "$(awk -v a="$t" -v b="$su2" 'BEGIN {print b / a}')" \
    "$(awk -v b="$su2" 'BEGIN {print b / 5}')" "$cycles" "$orders" "$cl" "$cd"
  {
    echo "naca0012_su2,m0.8_$smoother,mesh_seconds,$m,s,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,solve_seconds,$s,s,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,total_seconds,$t,s,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,su2_over_cartwheel,$(awk -v a="$t" -v b="$su2" 'BEGIN {print b / a}'),ratio,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,cycles,$cycles,count,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,orders,$orders,orders,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,CL,$cl,1,$threads,$cells"
    echo "naca0012_su2,m0.8_$smoother,CD,$cd,1,$threads,$cells"
  } >> "$csv.tmp"
done
done
mv "$csv.tmp" "$csv"
echo "wrote $csv"
