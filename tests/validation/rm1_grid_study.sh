#!/usr/bin/env bash
# RM-1 static grid study (the solver issue; the method's paper: its loads differ by under 3%
# between 3.4M and 6.0M cells): M 1.6, alpha 3 deg, roll 0, canards 0, on three meshes of the
# quickstart case shifted by one refinement level each way (body, canards, bow-shock cone and
# vortex shell together: 0.31M, 0.97M and 3.86M cells), CYCLES W-cycles each (default
# 200: the fine mesh's C_N still moves by 0.1% per 25 cycles at cycle 125). Prints per mesh the cells, residual
# drop and C_A C_N C_m C_l, and the change of each between consecutive meshes; writes
# BUILD/validation/rm1_grid_study.csv. With --check (the slow ctest), fails unless C_A and C_l
# change by under 3% from the medium to the fine mesh (the paper's criterion) and C_A changes
# less there than from the coarse to the medium mesh. C_N and C_m are reported, not asserted:
# they do not converge yet at these sizes: the canard-vortex shell's cell size is what moves
# them (refined alone on the medium mesh it moves C_m by a third, the cone by 4%, the tails,
# body or canards by 2% or less; tests/validation/rm1_refinement_probes.sh, docs/solver.md;
# with the shell alone at 1/8, 1/16 and 1/32 D both converge at second order, C_N to 0.6%).
#   [CARTWHEEL_BUILD_DIR=DIR] tests/validation/rm1_grid_study.sh [--check] [CYCLES]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
cycles=${1:-200}

. "$top/tests/validation/rm1_cases.sh"
validation_work rm1_grid_study

echo "RM-1 grid study: M 1.6, alpha 3, roll 0, canards 0; $cycles W-cycles a mesh"
printf '%-8s %10s %8s %10s %10s %10s %10s %8s\n' mesh cells orders CA CN Cm Cl seconds
echo "mesh,cells,orders,CA,CN,Cm,Cl,seconds" > "$csv.tmp"
rows=()
for entry in "coarse -1" "medium 0" "fine 1"; do
  set -- $entry
  name=$1; shift_levels=$2; dir=$work/$name
  rm1_case_at "$shift_levels" "$dir"
  [ "$dir/mesh.cwm" -nt "$build/bin/mesher" ] && [ "$dir/mesh.cwm" -nt "$dir/case.toml" ] ||
    "$build/bin/mesher" -q "$dir/case.toml" -o "$dir/mesh.cwm"
  t0=$(date +%s.%N)
  "$build/bin/solver" "$dir/case.toml" --mesh "$dir/mesh.cwm" --cycles "$cycles" -o "$dir" \
    > "$dir/solver.log" 2>&1 || { tail -n 5 "$dir/solver.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  cells=$(sed -n 's/.*solver: \([0-9]*\) cells.*/\1/p' "$dir/solver.log" | head -n 1)
  orders=$(sed -n 's/.*residual down \([0-9.]*\) orders.*/\1/p' "$dir/solver.log" | tail -n 1)
  loads=$(tail -n 1 "$dir/forces.csv" | awk -F, '{ printf "%s %s %s %s", $5, $6, $9, $8 }')
  seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.0f", b - a }')
  set -- $loads
  printf '%-8s %10s %8s %10.5f %10.5f %10.5f %10.5f %8s\n' "$name" "$cells" "$orders" "$1" "$2" "$3" "$4" "$seconds"
  echo "$name,$cells,$orders,$1,$2,$3,$4,$seconds" >> "$csv.tmp"
  rows+=("$1 $2 $3 $4")
done
mv "$csv.tmp" "$csv"

# Changes between consecutive meshes, relative to the finer one's value (percent).
awk -v a="${rows[0]}" -v b="${rows[1]}" -v c="${rows[2]}" -v check="$check" '
  function pct(x, y) { return y == 0 ? 0 : 100 * (x - y) / y }
  function abs(x) { return x < 0 ? -x : x }
  BEGIN {
    split(a, p); split(b, q); split(c, r); split("CA CN Cm Cl", name)
    printf "change, percent of the finer mesh\n"
    printf "  %-4s %16s %16s\n", "", "coarse->medium", "medium->fine"
    bad = 0
    for (k = 1; k <= 4; ++k) {
      d1 = pct(p[k], q[k]); d2 = pct(q[k], r[k])
      printf "  %-4s %15.2f%% %15.2f%%\n", name[k], d1, d2
      if ((k == 1 || k == 4) && abs(d2) >= 3) { bad = 1; printf "  %s: over 3%%\n", name[k] }
      if (k == 1 && abs(d2) >= abs(d1)) { bad = 1; printf "  %s does not converge\n", name[k] }
    }
    exit check && bad
  }'
echo "wrote $csv"
