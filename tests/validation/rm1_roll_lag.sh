#!/usr/bin/env bash
# RM-1 rolling at 8.75 Hz with the canards fixed at 15 deg (M 1.6, alpha 3: the method paper's
# Fig. 9), on the coarse mesh of cases/rm1-dither-coarse (body cells 1/4 D, canards 1/16 D):
# the dynamic C_N and C_Y against sequential-static ones, the lag and the peak ratio.
#   - Sequential static: the same case rolled 1000 times slower (0.00875 Hz), 5 deg a step over
#     a revolution (both canards deflect the same way, so rolled by 180 deg their control
#     reverses: the loads repeat every 360 deg), each step converged 4 orders:
#     at that rate every step is a steady solution at its roll angle (the quasi-steady check
#     of tests/validation/agard_ct5_quasi_steady.sh, here in 3D).
#   - Dynamic: 8.75 Hz at DEG degrees of roll a step (default 2; the paper: 2, 1 and 0.58), one
#     revolution from the freestream; the second half (the flow travels some 36 body lengths a
#     revolution, so the start is long gone) is compared.
# Lag: the shift d (deg of roll, by 0.1 deg) that minimises sum (C(phi) - C_static(phi - d))^2
# over the compared half, C_static interpolated periodically; peak ratio: the dynamic
# coefficient's range over the static one's, over the same roll angles. Writes BUILD/validation/rm1_roll_lag.csv.
# With --check (the slow ctest) fails unless, at the last DEG, the C_N shift is 3 to 10 deg in
# size and the C_N range within 10% of the static one (the paper: about 6 deg, peaks close).
#   [CARTWHEEL_BUILD_DIR=DIR] tests/validation/rm1_roll_lag.sh [--check] [DEG ...]
# About 4 min for the statics and 5 to 10 min a dynamic run at 2 deg on 2 cores.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
degs=("$@")
[ ${#degs[@]} -gt 0 ] || degs=(2)
. "$top/tests/validation/rm1_cases.sh"
validation_work rm1_roll_lag

# The coarse rolling case: rm1-roll with rm1-dither-coarse's geometry and refinement.
sed -e 's/^max_level = 10 .*/max_level = 7/' -e 's/^max_level = 12.*/max_level = 9/' \
    -e 's/^shape = "missile" .*/shape = "missile"\nbody = { azimuthal_segments = 48, axial_spacing = 0.5 }/' \
    -e 's/^cell_size = 0.5$/cell_size = 2.0/' -e 's/^cell_size = 0.125$/cell_size = 1.0/' \
    -e '/^vtk_every/d' -e '/^restart_every/d' \
    "$top/cases/rm1-roll/case.toml" | write_if_changed "$work/base.toml"
grep -q "^max_level = 7" "$work/base.toml" && grep -q "azimuthal_segments = 48" "$work/base.toml" &&
  grep -q "^fixed_deg = 15.0" "$work/base.toml" || { echo "case edits failed: $work/base.toml" >&2; exit 1; }
mesh=$work/mesh.cwm
if [ ! -f "$mesh" ] || [ "$work/base.toml" -nt "$mesh" ] || [ "$build/bin/mesher" -nt "$mesh" ]; then
  "$build/bin/mesher" -q "$work/base.toml" -o "$mesh"
fi

# run NAME FREQUENCY_HZ STEPS_PER_REVOLUTION STEPS INNER_CYCLES DROP: the rolling solve.
run() {
  local dir=$work/$1
  mkdir -p "$dir"
  sed -e "s/^frequency_hz = .*/frequency_hz = $2/" \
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

run static 0.00875 72 72 300 4
for deg in "${degs[@]}"; do
  n=$(awk -v d="$deg" 'BEGIN { printf "%d", 360 / d + 0.5 }')
  run "dynamic_$deg" 8.75 "$n" "$n" 50 3
done

echo "deg_per_step,coefficient,lag_deg,peak_ratio,static_range,dynamic_range" >"$csv"
for deg in "${degs[@]}"; do
  for coefficient in CN CY; do
    awk -F, -v want="$coefficient" -v deg="$deg" '
      FNR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
      FILENAME ~ /static/ { s_c[int($col["phi_deg"] / 5 + 0.5) % 72] = $col[want]; ns++; next }
      $col["phi_deg"] > 180 { d_phi[nd] = $col["phi_deg"]; d_c[nd++] = $col[want] }
      function static_at(p,   x, k, w) { # periodic (360 deg), linear between the 5-deg samples
        x = (p % 360 + 360) % 360 / 5
        k = int(x); w = x - k
        return (1 - w) * s_c[k % 72] + w * s_c[(k + 1) % 72]
      }
      END {
        if (nd == 0 || ns != 72) { print "rm1_roll_lag: no rows to compare" > "/dev/stderr"; exit 1 }
        best = 1e300
        for (d = -30; d <= 30.0001; d += 0.1) {
          e = 0
          for (k = 0; k < nd; ++k) { r = d_c[k] - static_at(d_phi[k] - d); e += r * r }
          if (e < best) { best = e; lag = d }
        }
        smin = 1e300; smax = -1e300; for (k = 0; k < nd; ++k) { v = static_at(d_phi[k]); if (v < smin) smin = v; if (v > smax) smax = v }
        dmin = 1e300; dmax = -1e300; for (k = 0; k < nd; ++k) { if (d_c[k] < dmin) dmin = d_c[k]; if (d_c[k] > dmax) dmax = d_c[k] }
        printf "%s,%s,%.1f,%.4f,%.5f,%.5f\n", deg, want, lag, (dmax - dmin) / (smax - smin), smax - smin, dmax - dmin
      }' "$work/static/out/forces.csv" "$work/dynamic_$deg/out/forces.csv" >>"$csv"
  done
done
column -s, -t "$csv"
echo "table: $csv"
if [ $check = 1 ]; then
  awk -F, -v deg="${degs[-1]}" '$1 == deg && $2 == "CN" {
    d = $3 < 0 ? -$3 : $3
    if (d < 3 || d > 10 || $4 < 0.9 || $4 > 1.1) { print "FAIL: C_N shift " $3 " deg, range ratio " $4; bad = 1 }
    found = 1 } END { exit !found || bad }' "$csv"
fi
