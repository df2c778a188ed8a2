#!/usr/bin/env bash
# RM-1 rolling at 8.75 Hz with the canards fixed at 15 deg (M 1.6, alpha 3: the method paper's
# Fig. 9): the dynamic C_N and C_Y against sequential-static ones, their shift in roll angle and
# the peak ratio, for the total and for the body, the canards and the tails.
#   - Sequential static: the same case rolled 1000 times slower (0.00875 Hz) over a revolution
#     (both canards deflect the same way, so rolled by 180 deg their control reverses: the loads
#     repeat every 360 deg), 5 deg a step converged 4 orders (the finer meshes: 10 deg, 3
#     orders); at that rate every step is a steady solution at its roll angle (the quasi-steady
#     check of tests/validation/agard_ct5_quasi_steady.sh, here in 3D).
#   - Dynamic: 8.75 Hz at DEG degrees of roll a step (default 2; the paper: 2, 1 and 0.58), one
#     revolution from the freestream; the second half (the flow travels some 36 body lengths a
#     revolution, so the start is long gone) is compared.
# scripts/roll-lag.py measures, per group of components: the lag d (deg of roll) that minimises
# sum (C(phi) - C_static(phi - d))^2 over the compared half (positive: the dynamic loads come
# later), and the peak ratio (the dynamic range over the static one at the same roll angles).
# Writes BUILD/validation/rm1_roll_lag[_MESH].csv and .png.
# MESH (environment, default coarse): coarse, the mesh of cases/rm1-dither-coarse (52k cells,
# body cells 1/4 D, canards 1/16 D); 0.3m, cases/rm1-roll with every max_level one lower and its
# vortex box's cells doubled (0.40M control volumes); 1m, cases/rm1-roll as it is (1.0M cells).
# The finer meshes run with [solver] wall_cfl = 2.
# With --check (the slow ctest) fails unless, at the last DEG:
#   - the tails' C_N lags the static one by 5 to 11 deg: the roll while the canards' wake
#     travels the 15.75 D from their trailing edge (x = 3.5 D) to the tails' mid-chord
#     (x = 19.25 D), at omega D / V = 0.0087: 7.9 deg;
#   - the canards' C_N and C_Y do not lag (within 1 deg);
#   - the total C_N shift is 3 to 10 deg in size and its range within 10% of the static one
#     (the paper: about 6 deg, peaks close to static).
#   [CARTWHEEL_BUILD_DIR=DIR] [MESH=coarse|0.3m|1m] tests/validation/rm1_roll_lag.sh [--check] [DEG ...]
# On 2 cores: coarse, 2 min for the statics and 4 min a dynamic run (2, 1 or 0.58 deg); 0.3m,
# 23 min for the statics and 23 min a 1-deg run.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
degs=("$@")
[ ${#degs[@]} -gt 0 ] || degs=(2)
. "$top/tests/validation/rm1_cases.sh"
mesh_size=${MESH:-coarse}
if [ "$mesh_size" = coarse ]; then validation_work rm1_roll_lag; else validation_work "rm1_roll_lag_$mesh_size"; fi

case $mesh_size in
  coarse) # rm1-roll with rm1-dither-coarse's geometry and refinement.
    sed -e 's/^max_level = 10 .*/max_level = 7/' -e 's/^max_level = 12.*/max_level = 9/' \
        -e 's/^shape = "missile" .*/shape = "missile"\nbody = { azimuthal_segments = 48, axial_spacing = 0.5 }/' \
        -e 's/^cell_size = 0.5$/cell_size = 2.0/' -e 's/^cell_size = 0.125$/cell_size = 1.0/' \
        -e '/^vtk_every/d' -e '/^restart_every/d' \
        "$top/cases/rm1-roll/case.toml" | write_if_changed "$work/base.toml"
    grep -q "^max_level = 7" "$work/base.toml" && grep -q "azimuthal_segments = 48" "$work/base.toml" ||
      { echo "case edits failed: $work/base.toml" >&2; exit 1; } ;;
  # The finer meshes resolve the canards' trailing edges in thin cut cells that stall the
  # smoother at its default CFL (docs/solver.md, "Cut cells and the CFL number"): wall_cfl = 2.
  0.3m) # as benchmarks/unsteady_rm1.sh's 0.3m
    text=$(rm1_roll_one_level_lower)
    sed -e '/^vtk_every/d' -e '/^restart_every/d' -e 's/^\[time\]/[solver]\nwall_cfl = 2.0\n\n[time]/' \
      <<<"$text" | write_if_changed "$work/base.toml" ;;
  1m)
    sed -e '/^vtk_every/d' -e '/^restart_every/d' -e 's/^\[time\]/[solver]\nwall_cfl = 2.0\n\n[time]/' \
      "$top/cases/rm1-roll/case.toml" |
      write_if_changed "$work/base.toml" ;;
  *) echo "MESH=$mesh_size: coarse, 0.3m or 1m" >&2; exit 2 ;;
esac
[ "$mesh_size" = coarse ] || grep -q "^wall_cfl = 2.0" "$work/base.toml" ||
  { echo "no wall_cfl in $work/base.toml" >&2; exit 1; }
grep -q "^fixed_deg = 15.0" "$work/base.toml" || { echo "no fixed_deg = 15.0 in $work/base.toml" >&2; exit 1; }
mesh=$work/mesh.cwm
if [ ! -f "$mesh" ] || [ "$work/base.toml" -nt "$mesh" ] || [ "$build/bin/mesher" -nt "$mesh" ]; then
  "$build/bin/mesher" -q "$work/base.toml" -o "$mesh"
fi

# run NAME FREQUENCY_HZ STEPS_PER_REVOLUTION STEPS INNER_CYCLES DROP [deep]: the rolling solve;
# with "deep" each step runs to the drop (no settled-loads window, no predictor), else with the
# case's window and predictor.
run() {
  local dir=$work/$1 deep=()
  [ "${7:-}" = deep ] && deep=(-e '/^inner_loads_\|^predictor/d')
  mkdir -p "$dir"
  sed "${deep[@]}" -e "s/^frequency_hz = .*/frequency_hz = $2/" \
      -e "s/^steps_per_revolution = .*/steps_per_revolution = $3/" \
      -e "s/^revolutions = .*/steps = $4/" \
      -e "s/^inner_cycles = .*/inner_cycles = $5\ninner_residual_drop = $6/" \
      "$work/base.toml" | write_if_changed "$dir/case.toml"
  local rows=0
  [ -f "$dir/out/steps.csv" ] && rows=$(($(wc -l <"$dir/out/steps.csv") - 1))
  # Rerun unless a finished run (all its steps: an interrupted one writes its tables too) is
  # newer than the case, the mesh and the solver.
  if [ "$rows" != "$4" ] || [ "$dir/case.toml" -nt "$dir/out/forces.csv" ] ||
     [ "$mesh" -nt "$dir/out/forces.csv" ] || [ "$build/bin/solver" -nt "$dir/out/forces.csv" ]; then
    local start=$(date +%s)
    "$build/bin/solver" -q "$dir/case.toml" --mesh "$mesh" -o "$dir/out" >"$dir/solver.log" 2>&1 ||
      { echo "$1 failed (tail of $dir/solver.log):" >&2; tail -n 5 "$dir/solver.log" >&2; exit 1; }
    echo "$1: $(($(date +%s) - start)) s"
  fi
  awk -F, 'NR > 1 { c += $3; o += $4; w += $5; n++ } END {
    printf "  %d steps, %.1f inner cycles and %.2f orders a step, %.2f s a step\n", n, c / n, o / n, w / n }' \
    "$dir/out/steps.csv"
}

# The statics: every 5 deg to 4 orders on the coarse mesh; on the finer ones (some 50 inner
# cycles a step to 4 orders at 0.40M cells) every 10 deg to 3 orders.
if [ "$mesh_size" = coarse ]; then run static 0.00875 72 72 300 4 deep
else run static 0.00875 36 36 200 3 deep; fi
for deg in "${degs[@]}"; do
  n=$(awk -v d="$deg" 'BEGIN { printf "%d", 360 / d + 0.5 }')
  run "dynamic_$deg" 8.75 "$n" "$n" 50 3
done

runs=()
for deg in "${degs[@]}"; do runs+=("${deg}deg=$work/dynamic_$deg/out/forces.csv"); done
"$top/scripts/roll-lag.py" --static "$work/static/out/forces.csv" --from 180 --csv "$csv" \
  --png "${csv%.csv}.png" --title "RM-1 rolling at 8.75 Hz, canards at 15 deg ($mesh_size mesh)" \
  "${runs[@]}"
echo "table: $csv; plot: ${csv%.csv}.png"
if [ $check = 1 ]; then
  awk -F, -v run="${degs[-1]}deg" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $col["run"] != run { next }
    { key = $col["group"] " " $col["coefficient"]; lag = $col["lag_deg"]; ratio = $col["peak_ratio"] }
    key == "tails CN" { found++; if (lag < 5 || lag > 11) { print "FAIL: tails C_N lag " lag " deg (5 to 11)"; bad = 1 } }
    key ~ /^canards/ { found++; if (lag < -1 || lag > 1) { print "FAIL: " key " lag " lag " deg (within 1)"; bad = 1 } }
    key == "total CN" { found++; d = lag < 0 ? -lag : lag
      if (d < 3 || d > 10 || ratio < 0.9 || ratio > 1.1) { print "FAIL: total C_N shift " lag " deg, range ratio " ratio; bad = 1 } }
    END { if (found != 4) print "FAIL: " found " of the 4 checked rows for " run; exit found != 4 || bad }' "$csv"
fi
