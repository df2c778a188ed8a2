#!/usr/bin/env bash
# AGARD CT5 both ways (the method paper's Fig. 5): the NACA 0012 pitching at M 0.755,
# alpha(t) = 0.016 + 2.51 sin(omega t) deg, k = 0.0814, solved with the whole mesh pitching
# (cases/agard-ct5-domain: rigid ALE, one mesh) and with the airfoil pitching through a fixed
# mesh (cases/agard-ct5: premeshed steps and remap operators), 3 cycles each, at STEPS steps
# a cycle (default 36 72 144). Compares the CN(alpha) loops of the third cycle at equal phase
# (scripts/pitch-loops.py): per step count the domain and relative loops, and each treatment
# against its finest step count (the time-step study). Works in BUILD/validation/agard_ct5_loops
# (one folder per treatment and step count, reused by later runs: make remakes only what is
# out of date) and writes BUILD/validation/agard_ct5_loops_S.csv (S: the step counts joined by
# _; one row per run) and agard_ct5_loops_S.png (the loops).
# With --check fails unless, at every step count, the two treatments agree within 0.02 in CN
# at every phase of the third cycle.
#   [CARTWHEEL_BUILD_DIR=DIR] tests/validation/agard_ct5_loops.sh [--check] [STEPS ...]
# About 1 to 1.5 min a cycle of 36 steps per treatment on 2 cores (the relative one meshes too).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(36 72 144)
. "$top/tests/validation/rm1_cases.sh"
validation_work agard_ct5_loops
csv=$build/validation/agard_ct5_loops_$(IFS=_; echo "${steps[*]}").csv
python=/usr/bin/python3
[ -x "$python" ] || python=python3

# case_copy TREATMENT N: the case of that treatment with N steps a cycle in work/TREATMENT_N.
case_copy() {
  local src=agard-ct5 dir=$work/$1_$2
  [ "$1" = domain ] && src=agard-ct5-domain
  mkdir -p "$dir"
  sed -e "s/^steps_per_cycle = 72 .*/steps_per_cycle = $2/" "$top/cases/$src/case.toml" |
    write_if_changed "$dir/case.toml"
  grep -q "^steps_per_cycle = $2\$" "$dir/case.toml" || { echo "case edit failed: $dir" >&2; exit 1; }
  printf 'CASE := case.toml\nOUT  := out\ninclude %s/cases/pipeline.mk\n' "$top" |
    write_if_changed "$dir/Makefile"
}

status=0
runs=()
for n in "${steps[@]}"; do
  for treatment in domain relative; do
    case_copy $treatment "$n"
    dir=$work/${treatment}_$n
    start=$(date +%s)
    if ! make -C "$dir" -j2 BIN="$build/bin" >"$dir/make.log" 2>&1; then
      echo "$treatment, $n steps a cycle: make failed (tail of $dir/make.log):" >&2
      tail -n 8 "$dir/make.log" >&2
      exit 1
    fi
    echo "$treatment, $n steps a cycle: $(($(date +%s) - start)) s (make, $dir/out/solve.txt)"
    awk -F, 'NR > 1 { c += $3; o += $4; g += $7; n++ } END {
      printf "  inner cycles %.1f a step, %.2f orders, %d positivity guards\n", c / n, o / n, g }' \
      "$dir/out/solve/steps.csv"
  done
  echo "at $n steps a cycle, relative against domain:"
  "$python" "$top/scripts/pitch-loops.py" --steps-per-cycle "$n" --cycle 3 \
    --csv "$work/both_ways_$n.csv" \
    "domain=$work/domain_$n/out/solve/forces.csv" \
    "relative=$work/relative_$n/out/solve/forces.csv"
  worst=$(awk -F, '$1 == "relative" { print $4 }' "$work/both_ways_$n.csv")
  if awk -v w="$worst" 'BEGIN { exit !(w > 0.02) }'; then
    echo "  FAIL: the treatments differ by $worst in CN (limit 0.02)"
    status=1
  fi
  runs+=("domain $n=$work/domain_$n/out/solve/forces.csv:$n"
         "relative $n=$work/relative_$n/out/solve/forces.csv:$n")
done

finest=${steps[-1]}
for treatment in domain relative; do
  echo "time-step study, $treatment, against $finest steps a cycle:"
  study=("$treatment $finest=$work/${treatment}_$finest/out/solve/forces.csv:$finest")
  for n in "${steps[@]}"; do
    [ "$n" = "$finest" ] || study+=("$treatment $n=$work/${treatment}_$n/out/solve/forces.csv:$n")
  done
  "$python" "$top/scripts/pitch-loops.py" --steps-per-cycle "$finest" --cycle 3 \
    --csv "$work/study_$treatment.csv" "${study[@]}"
done

png=()
"$python" -c "import matplotlib" 2>/dev/null && png=(--png "${csv%.csv}.png")
"$python" "$top/scripts/pitch-loops.py" --steps-per-cycle "$finest" --cycle 3 \
  --title "AGARD CT5, third cycle: domain (rigid ALE) and relative (remap)" \
  --csv "$csv" "${png[@]}" "${runs[@]}" >/dev/null
[ ${#png[@]} -gt 0 ] && echo "loops: ${csv%.csv}.png"
echo "table: $csv"
if [ $check = 1 ]; then exit $status; fi
exit 0
