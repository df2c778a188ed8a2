#!/usr/bin/env bash
# Benchmark of the dual-time solver on RM-1 rolling at 8.75 Hz, canards held at 15 deg, 1 deg of
# roll a step (cases/rm1-roll; issue target: at most 15 s a 1-deg step at about 1M cells, 2
# cores). For each mesh size (the case's 1M control volumes, and 0.3M with every max_level one
# lower) it meshes the case, converges the steady flow (STEADY W-cycles, default 60) as the
# start, runs STEPS physical steps (default 4) and prints the median wall time per step, the
# inner cycles per step, the time a revolution would take and the peak memory per cell. Then,
# for the sizes in DEEP_SIZES (default "0.3m"; "" for none), the same steps again asked for 2
# orders more than the first run's mean orders a step, with no settled-loads window and up to
# DEEP_CYCLES (default 100) cycles a step, and the largest difference of CA, CN and Cm between
# the two runs over the steps, relative to each coefficient (the issue's target: within 0.5%),
# and of CY, Cl, Cn in coefficient units; with the orders the deeper run reached. Writes
# BUILD/benchmarks/unsteady_rm1.csv (benchmark,case,metric,value,unit,threads,cells). The
# processor's vector extension is printed: compare ratios measured in one run.
#   [CARTWHEEL_BUILD_DIR=DIR] [DEEP_SIZES=...] [DEEP_CYCLES=N] benchmarks/unsteady_rm1.sh \
#     [STEPS] [STEADY] [SIZES]
# SIZES: "1m 0.3m" (default), or one of them.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/validation/rm1_cases.sh"
build=${CARTWHEEL_BUILD_DIR:-$top/build}
mesher=$build/bin/mesher
solver=$build/bin/solver
for exe in "$mesher" "$solver"; do [ -x "$exe" ] || { echo "build first: $exe is missing" >&2; exit 1; }; done
steps=${1:-4}
steady=${2:-60}
sizes=${3:-"1m 0.3m"}
threads=$(nproc)
work=$build/benchmarks/unsteady_rm1
mkdir -p "$work"
csv=$build/benchmarks/unsteady_rm1.csv
echo "benchmark,case,metric,value,unit,threads,cells" > "$csv.tmp"
grep -qw avx512f /proc/cpuinfo && simd=AVX-512 || { grep -qw avx2 /proc/cpuinfo && simd=AVX2 || simd=baseline; }
echo "unsteady_rm1: $threads threads, $simd, $steps steps after $steady steady W-cycles"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

for size in $sizes; do
  dir=$work/$size
  mkdir -p "$dir"
  case $size in
    1m) cp "$top/cases/rm1-roll/case.toml" "$dir/case.toml" ;;
    0.3m) rm1_roll_one_level_lower > "$dir/case.toml" ;;
    *) echo "unknown size $size (1m or 0.3m)" >&2; exit 2 ;;
  esac
  [ "$dir/mesh.cwm" -nt "$mesher" ] && [ "$dir/mesh.cwm" -nt "$dir/case.toml" ] ||
    "$mesher" -q "$dir/case.toml" -o "$dir/mesh.cwm"
  # The steady start: the same case at rest (no motion, no [time] unsteady keys).
  awk '/^\[motion.roll\]/{skip=1} /^\[output\]/{skip=0; print "[time]\ncycles = '"$steady"'\n"} !skip' \
    "$dir/case.toml" | sed 's/^fixed_deg/# fixed_deg/' > "$dir/steady.toml"
  # Keep the canards' fixed deflection in the steady case: it is the mesh's geometry anyway.
  "$solver" -q "$dir/steady.toml" --mesh "$dir/mesh.cwm" -o "$dir/steady" >/dev/null 2>&1 || {
    echo "steady start failed (see $dir/steady)" >&2; exit 1; }
  log=$dir/unsteady.log
  "$solver" "$dir/case.toml" --mesh "$dir/mesh.cwm" -o "$dir/unsteady" --steps "$steps" \
    --restart "$dir/steady/restart.cwr" >"$log" 2>&1
  cells=$(grep -m1 -o 'solver: [0-9]* cells' "$log" | grep -o '[0-9]*')
  per_step=$(awk -F, 'NR > 1 {print $5}' "$dir/unsteady/steps.csv" | median)
  cycles=$(awk -F, 'NR > 1 {n++; c += $3} END {printf "%.1f", c / n}' "$dir/unsteady/steps.csv")
  memory=$(grep -o 'peak memory [0-9]* bytes per cell' "$log" | grep -o '[0-9]*' | tail -1)
  hours=$(awk -v s="$per_step" 'BEGIN {printf "%.2f", s * 360 / 3600}')
  printf '  %-5s %8d cells: %6.2f s per 1-deg step (median of %d), %s inner cycles per step, %s h a revolution, %s B per cell\n' \
    "$size" "$cells" "$per_step" "$steps" "$cycles" "$hours" "$memory"
  if [[ " ${DEEP_SIZES-0.3m} " == *" $size "* ]]; then
    drop=$(awk -F, 'NR > 1 {n++; o += $4} END {d = int(o / n + 0.999) + 2; if (d > 16) d = 16; print d}' \
      "$dir/unsteady/steps.csv")
    sed -e '/^inner_loads_/d' -e '/^inner_cycles/d' -e '/^inner_residual_drop/d' \
      -e "s/^\[time\]/[time]\ninner_cycles = ${DEEP_CYCLES:-100}\ninner_residual_drop = $drop/" \
      "$dir/case.toml" > "$dir/deep.toml"
    "$solver" "$dir/deep.toml" --mesh "$dir/mesh.cwm" -o "$dir/deep" --steps "$steps" \
      --restart "$dir/steady/restart.cwr" >"$dir/deep.log" 2>&1
    deep_cycles=$(awk -F, 'NR > 1 {n++; c += $3} END {printf "%.1f", c / n}' "$dir/deep/steps.csv")
    deep_orders=$(awk -F, 'NR > 1 {n++; o += $4} END {printf "%.2f", o / n}' "$dir/deep/steps.csv")
    orders=$(awk -F, 'NR > 1 {n++; o += $4} END {printf "%.2f", o / n}' "$dir/unsteady/steps.csv")
    differences=$(awk -F, '
      NR == FNR { if (FNR == 1) for (i = 1; i <= NF; ++i) col[$i] = i; else for (k in col) a[FNR, k] = $col[k]; next }
      FNR > 1 { for (k in col) b[FNR, k] = $col[k]; rows = FNR }
      END {
        split("CA CN Cm", rel, " "); split("CY Cl Cn", abs_, " ")
        for (r = 2; r <= rows; ++r) {
          for (j in rel) { k = rel[j]; d = a[r, k] - b[r, k]; d = d < 0 ? -d : d; m = b[r, k] < 0 ? -b[r, k] : b[r, k]
            if (m > 0 && 100 * d / m > worst_rel) worst_rel = 100 * d / m }
          for (j in abs_) { k = abs_[j]; d = a[r, k] - b[r, k]; d = d < 0 ? -d : d; if (d > worst_abs) worst_abs = d }
        }
        printf "%.4f %.2g", worst_rel, worst_abs }' "$dir/unsteady/forces.csv" "$dir/deep/forces.csv")
    read -r worst_rel worst_abs <<<"$differences"
    printf '        %s orders a step; asked for %d: %s orders in %s inner cycles a step; CA, CN, Cm within %s%%, CY, Cl, Cn within %s\n' \
      "$orders" "$drop" "$deep_orders" "$deep_cycles" "$worst_rel" "$worst_abs"
    {
      echo "unsteady_rm1,rm1-roll-$size,deep_inner_cycles_per_step,$deep_cycles,cycles,$threads,$cells"
      echo "unsteady_rm1,rm1-roll-$size,deep_orders_per_step,$deep_orders,orders,$threads,$cells"
      echo "unsteady_rm1,rm1-roll-$size,loads_difference_percent,$worst_rel,%,$threads,$cells"
    } >> "$csv.tmp"
  fi
  {
    echo "unsteady_rm1,rm1-roll-$size,seconds_per_step,$per_step,s,$threads,$cells"
    echo "unsteady_rm1,rm1-roll-$size,inner_cycles_per_step,$cycles,cycles,$threads,$cells"
    echo "unsteady_rm1,rm1-roll-$size,hours_per_revolution,$hours,h,$threads,$cells"
    echo "unsteady_rm1,rm1-roll-$size,peak_memory_per_cell,$memory,B,$threads,$cells"
  } >> "$csv.tmp"
done
mv "$csv.tmp" "$csv"
echo "wrote $csv"
