#!/usr/bin/env bash
# The quasi-steady limit of the AGARD CT5 pitching (the dual-time solver against the steady
# one): cases/agard-ct5-domain at reduced frequency K (default 0.0001, 814 times slower than
# the experiment's 0.0814), one cycle of 12 steps, each step converged 4 orders (at most 300
# W-cycles). At such a k the time derivative is negligible, so CN at each step's incidence must
# be the steady solver's CN at that incidence, on the same mesh, but for a lag proportional to
# k: at k = 0.001 CN at alpha 0.016 deg is 0.0062 above the steady value on the down stroke and
# 0.0065 below on the up stroke, at 0.0001 0.0007 (Theodorsen's C(k) puts the flat plate's lag
# at about k (ln(2 / k) - 0.58) times the CN amplitude: 0.0037 and 0.0005 here), so the
# limit is checked at 0.0001. Compared at the steps of
# phase 90, 180, 270 and 360 deg (alpha 2.526, 0.016, -2.494, 0.016 deg), steady solves
# converged 6 orders. Writes BUILD/validation/agard_ct5_quasi_steady.csv.
# With --check fails unless every |CN - CN_steady| <= 0.005.
#   [CARTWHEEL_BUILD_DIR=DIR] tests/validation/agard_ct5_quasi_steady.sh [--check] [K]
# About 3 min on 2 cores.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
k=${1:-0.0001}
. "$top/tests/validation/rm1_cases.sh"
validation_work agard_ct5_quasi_steady

# The pitching case at k, one cycle of 12 steps, deep inner convergence (4 orders a step, not
# the case's settled-loads window).
dir=$work/pitching
mkdir -p "$dir"
sed -e "s/^reduced_frequency = .*/reduced_frequency = $k/" \
    -e "s/^steps_per_cycle = .*/steps_per_cycle = 12\ninner_cycles = 300\ninner_residual_drop = 4/" \
    -e "s/^oscillations = .*/oscillations = 1/" -e "/^inner_loads_/d" \
    "$top/cases/agard-ct5-domain/case.toml" | write_if_changed "$dir/case.toml"
grep -q "^reduced_frequency = $k\$" "$dir/case.toml" && grep -q "^inner_cycles = 300" "$dir/case.toml" ||
  { echo "case edit failed: $dir/case.toml" >&2; exit 1; }
printf 'CASE := case.toml\nOUT  := out\ninclude %s/cases/pipeline.mk\n' "$top" |
  write_if_changed "$dir/Makefile"
if ! make -C "$dir" -j2 BIN="$build/bin" >"$dir/make.log" 2>&1; then
  echo "the pitching run failed (tail of $dir/make.log):" >&2
  tail -n 8 "$dir/make.log" >&2
  exit 1
fi
mesh=$dir/out/meshes/step_0000.cwm
forces=$dir/out/solve/forces.csv
awk -F, 'NR > 1 { printf "step %2d: %3d inner cycles, %.2f orders\n", $1, $3, $4 }' \
  "$dir/out/solve/steps.csv"

# Steady solves on the same mesh at the incidences of steps 3, 6, 9 and 12.
echo "step,alpha_deg,CN_pitching,CN_steady,difference" >"$csv"
status=0
for step in 3 6 9 12; do
  row=$(awk -F, -v s="$step" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $1 == s { print $col["alpha_deg"], $col["CN"] }' "$forces")
  [ -n "$row" ] || { echo "$forces has no step $step" >&2; exit 1; }
  read -r alpha cn <<<"$row"
  sdir=$work/steady_$step
  mkdir -p "$sdir"
  awk -v a="$alpha" '
    /^\[motion\.pitching\]/ { skip = 1; next }
    /^\[time\]/ { skip = 1; print "[time]\ncycles = 400\nresidual_drop = 6\n"; next }
    /^\[/ { skip = 0 }
    skip { next }
    /^alpha_deg = / { print "alpha_deg = " a; next }
    { print }' "$top/cases/agard-ct5-domain/case.toml" | write_if_changed "$sdir/case.toml"
  if [ ! -f "$sdir/out/forces.csv" ] || [ "$sdir/case.toml" -nt "$sdir/out/forces.csv" ] ||
     [ "$mesh" -nt "$sdir/out/forces.csv" ] || [ "$build/bin/solver" -nt "$sdir/out/forces.csv" ]; then
    "$build/bin/solver" -q "$sdir/case.toml" --mesh "$mesh" -o "$sdir/out" >"$sdir/solver.log" 2>&1 ||
      { echo "steady solve at alpha $alpha failed (tail of $sdir/solver.log):" >&2; tail -n 5 "$sdir/solver.log" >&2; exit 1; }
  fi
  steady=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "CN") c = i; next } { v = $c } END { print v }' \
    "$sdir/out/forces.csv")
  line=$(awk -v s="$step" -v a="$alpha" -v p="$cn" -v q="$steady" \
    'BEGIN { d = p - q; printf "%d,%.6f,%.6f,%.6f,%.6f", s, a, p, q, d }')
  echo "$line" >>"$csv"
  echo "step $step, alpha $alpha deg: CN $cn pitching at k $k, $steady steady"
  if awk -v p="$cn" -v q="$steady" 'BEGIN { d = p - q; exit !(d > 0.005 || d < -0.005) }'; then
    echo "  FAIL: they differ by more than 0.005"
    status=1
  fi
done
echo "table: $csv"
if [ $check = 1 ]; then exit $status; fi
exit 0
