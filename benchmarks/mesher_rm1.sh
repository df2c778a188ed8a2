#!/usr/bin/env bash
# Benchmark of the mesher on the RM-1 missile (issue: 3.4M cells, cut and split cells and
# multigrid levels included, in at most 20 s on 2 cores, under 300 bytes of peak memory per
# cell). Prints a table and writes BUILD/benchmarks/mesher_rm1.csv
# (benchmark,case,metric,value,unit,threads,cells). Medians over REPEAT runs (default 3).
# BUILD is the build directory, build/ unless CARTWHEEL_BUILD_DIR names another.
#   [CARTWHEEL_BUILD_DIR=DIR] benchmarks/mesher_rm1.sh [REPEAT]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
mesher=$build/bin/mesher
[ -x "$mesher" ] || { echo "build first: $mesher is missing" >&2; exit 1; }
repeat=${1:-3}
work=$build/benchmarks/mesher_rm1
mkdir -p "$work"
csv=$build/benchmarks/mesher_rm1.csv
echo "benchmark,case,metric,value,unit,threads,cells" > "$csv.tmp"

# The quickstart case (about 1M cells) and a finer one (body 1/32 D, canards 1/256 D,
# bow-shock cone at 1/4 D: the paper's 3.4M-cell class).
cp "$top/cases/quickstart/case.toml" "$work/rm1-1M.toml"
sed -e 's/^max_level = 10 .*/max_level = 11/' -e 's/^max_level = 12.*/max_level = 13/' \
    -e '0,/^cell_size = 0.5/s//cell_size = 0.25/' \
    "$top/cases/quickstart/case.toml" > "$work/rm1-3.4M.toml"

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

run_case() { # name threads
  local name=$1 threads=$2 times=() mems=() cells=""
  for _ in $(seq "$repeat"); do
    local log
    log=$( { /usr/bin/time -f "wall %e rss_kb %M" "$mesher" "$work/$name.toml" \
             -o "$work/$name.cwm" --threads "$threads" ; } 2>&1 )
    times+=("$(sed -n 's/.*: info: \([0-9.]*\) s, .* cells\/s.*/\1/p' <<<"$log")")
    mems+=("$(sed -n 's/^wall .* rss_kb \([0-9]*\)$/\1/p' <<<"$log")")
    cells=$(sed -n 's/.*control volumes per multigrid level: \([0-9]*\).*/\1/p' <<<"$log")
    cut=$(sed -n 's/.*cut cells \([0-9]*\), split \([0-9]*\).*/\1/p' <<<"$log")
    split=$(sed -n 's/.*cut cells \([0-9]*\), split \([0-9]*\).*/\2/p' <<<"$log")
  done
  local t m
  t=$(printf '%s\n' "${times[@]}" | median)
  m=$(printf '%s\n' "${mems[@]}" | median)
  local per_cell rate
  per_cell=$(awk -v m="$m" -v c="$cells" 'BEGIN {printf "%.0f", m * 1024 / c}')
  rate=$(awk -v t="$t" -v c="$cells" 'BEGIN {printf "%.0f", c / t}')
  printf '%-10s threads %d: %8d cells (%d cut, %d split), %6.2f s, %8d cells/s, %5.0f MB peak, %4d bytes/cell\n' \
    "$name" "$threads" "$cells" "$cut" "$split" "$t" "$rate" "$(awk -v m="$m" 'BEGIN{print m/1024}')" "$per_cell"
  {
    echo "mesher_rm1,$name,wall_time,$t,s,$threads,$cells"
    echo "mesher_rm1,$name,cells_per_second,$rate,1/s,$threads,$cells"
    echo "mesher_rm1,$name,peak_memory_per_cell,$per_cell,bytes,$threads,$cells"
    echo "mesher_rm1,$name,cut_cells,$cut,count,$threads,$cells"
    echo "mesher_rm1,$name,split_cells,$split,count,$threads,$cells"
  } >> "$csv.tmp"
  eval "time_${name//[.-]/_}_$threads=$t"
}

grep -qw avx512f /proc/cpuinfo && simd=AVX-512 || { grep -qw avx2 /proc/cpuinfo && simd=AVX2 || simd=baseline; }
echo "mesher on RM-1, median of $repeat runs (mesh build; the file write is not included); $simd, load $(cut -d' ' -f1-3 /proc/loadavg)"
run_case rm1-1M 1
run_case rm1-1M 2
run_case rm1-3.4M 2
speedup=$(awk -v a="$time_rm1_1M_1" -v b="$time_rm1_1M_2" 'BEGIN {printf "%.2f", a / b}')
echo "speed-up 1 -> 2 threads on rm1-1M: $speedup"
echo "mesher_rm1,rm1-1M,speedup_1_to_2_threads,$speedup,ratio,2," >> "$csv.tmp"
mv "$csv.tmp" "$csv"
echo "wrote $csv"
