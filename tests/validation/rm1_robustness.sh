#!/usr/bin/env bash
# Robustness of the steady solver's 3D defaults (CFL 6, positivity floor 0.5, 5 stages,
# W-cycles) beyond the RM-1 grid-study condition: on the grid study's coarse RM-1 mesh
# (0.31M cells) at M 1.6 alpha 3, M 1.2 alpha 3 and M 3 alpha 8 (which diverged at every CFL
# before the floor), with the canards at 10 deg (its own mesh), and a sphere at M 0.5
# (0.28M cells). Each runs CYCLES W-cycles at most (default 150) with the case's defaults;
# prints the W-cycles to 6 orders and the loads, writes BUILD/validation/rm1_robustness.csv.
# With --check (the slow ctest) fails unless every case converges 6 orders within CYCLES.
#   [CARTWHEEL_BUILD_DIR=DIR] tests/validation/rm1_robustness.sh [--check] [CYCLES]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
cycles=${1:-150}
. "$top/tests/validation/rm1_cases.sh"
validation_work rm1_robustness

# The cases: name and a sed script applied to the coarse RM-1 case (sphere: its own file).
rm1_case_at -1 "$work/base"
sed_case() { # name sed-script
  mkdir -p "$work/$1"
  sed -e "$2" "$work/base/case.toml" | write_if_changed "$work/$1/case.toml"
}
sed_case m16_a3 ''
sed_case m12_a3 's/^mach = 1.6$/mach = 1.2/'
sed_case m30_a8 's/^mach = 1.6$/mach = 3.0/; s/^alpha_deg = 3.0$/alpha_deg = 8.0/'
sed_case canards10 's/^shape = "missile" .*/shape = "missile"\ncanards = { deflection = 10.0 }/'
grep -q "mach = 3.0" "$work/m30_a8/case.toml" && grep -q "alpha_deg = 8.0" "$work/m30_a8/case.toml" &&
  grep -q "deflection = 10.0" "$work/canards10/case.toml" || { echo "case edits failed" >&2; exit 1; }
mkdir -p "$work/sphere_m05"
write_if_changed "$work/sphere_m05/case.toml" <<'TOML'
[case]
name = "sphere-m05"
dimension = 3
[geometry]
max_level = 9
[[geometry.part]]
shape = "sphere"
radius = 0.5
subdivisions = 6
[domain]
lo = [-16.0, -16.0, -16.0]
hi = [16.0, 16.0, 16.0]
root_cells = [1, 1, 1]
[[refine]]
kind = "box"
lo = [-1.5, -1.5, -1.5]
hi = [3.0, 1.5, 1.5]
cell_size = 0.0625
[freestream]
mach = 0.5
alpha_deg = 0.0
[reference]
length = 1.0
area = 0.7853981633974483
moment_centre = [0.0, 0.0, 0.0]
[output]
folder = "."
TOML

echo "steady solver robustness (3D defaults), at most $cycles W-cycles a case"
printf '%-10s %8s %7s %8s %10s %10s %10s %8s\n' case cells cycles orders CA CN Cm seconds
echo "case,cells,cycles,orders,converged,CA,CN,Cm,seconds" > "$csv.tmp"
bad=0
for name in m16_a3 m12_a3 m30_a8 canards10 sphere_m05; do
  dir=$work/$name
  # The three coarse RM-1 cases share the base case's mesh (the freestream does not change it).
  geometry=$dir
  case $name in m16_a3 | m12_a3 | m30_a8) geometry=$work/base ;; esac
  mesh=$geometry/mesh.cwm
  [ "$mesh" -nt "$build/bin/mesher" ] && [ "$mesh" -nt "$geometry/case.toml" ] ||
    "$build/bin/mesher" -q "$geometry/case.toml" -o "$mesh"
  t0=$(date +%s.%N)
  status=0
  "$build/bin/solver" "$dir/case.toml" --mesh "$mesh" --cycles "$cycles" -o "$dir" \
    > "$dir/solver.log" 2>&1 || status=$?
  t1=$(date +%s.%N)
  seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.0f", b - a }')
  cells=$(sed -n 's/.*solver: \([0-9]*\) cells.*/\1/p' "$dir/solver.log" | head -n 1)
  if [ "$status" -ne 0 ]; then
    echo "$name: solver failed (exit $status): $(grep -E 'diverged|error' "$dir/solver.log" | tail -n 1)"
    echo "$name,$cells,,,false,,,,$seconds" >> "$csv.tmp"
    bad=1
    continue
  fi
  run=$(sed -n 's/.*steady: \([0-9]*\) cycles, residual down \([0-9.]*\) orders (\([a-z ]*\)).*/\1 \2 \3/p' \
    "$dir/solver.log" | tail -n 1)
  set -- $run
  done_cycles=$1; orders=$2; converged=false; [ "$3" = "converged" ] && converged=true
  loads=$(sed -n 's/.*loads: CA \([-0-9.]*\), CN \([-0-9.]*\), .* Cm \([-0-9.]*\), .*/\1 \2 \3/p' \
    "$dir/solver.log" | tail -n 1)
  set -- $loads
  printf '%-10s %8s %7s %8s %10.5f %10.5f %10.5f %8s\n' "$name" "$cells" "$done_cycles" "$orders" \
    "$1" "$2" "$3" "$seconds"
  echo "$name,$cells,$done_cycles,$orders,$converged,$1,$2,$3,$seconds" >> "$csv.tmp"
  [ "$converged" = true ] || { echo "  $name: not 6 orders in $cycles W-cycles"; bad=1; }
done
mv "$csv.tmp" "$csv"
echo "wrote $csv"
exit $((check && bad))
