#!/usr/bin/env bash
# A/B timing of two mesher binaries on the RM-1 cases of benchmarks/mesher_rm1.sh, alternated
# so that both see the same machine (the shared 2-core machine's own speed moves single runs
# by 20% within an hour: a difference is only believable as the ratio of medians of
# interleaved runs). Each round runs A then B (B then A on the next round) on
#   rm1-1M    the quickstart case (about 1M cells), 1 and 2 threads;
#   rm1-3.4M  mesher_rm1.sh's finer case, 2 threads (skipped with ROUNDS_FINE=0).
# Prints each run's mesh time (the mesher's own figure: the mesh build, the file write not
# included) and surface-union time, the medians, B's time over A's, whether A and B wrote the
# same mesh file byte for byte, and whether their summaries (control volumes per level, cut
# and split cells, fluid and body volumes to the digits printed) agree. (Before the union was
# put in a canonical order, a mesher's output could differ in its last bits with the heap
# layout alone, so a byte difference against an older binary is not by itself a change.)
#   [CARTWHEEL_BUILD_DIR=DIR] [ROUNDS_FINE=N] benchmarks/ab_mesher.sh A_MESHER B_MESHER [ROUNDS]
# (defaults: 5 rounds on rm1-1M, ROUNDS_FINE=3 on rm1-3.4M).
set -euo pipefail
usage="usage: benchmarks/ab_mesher.sh A_MESHER B_MESHER [ROUNDS]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
declare -A mesher=([A]=$1 [B]=$2)
rounds=${3:-5}
rounds_fine=${ROUNDS_FINE:-3}
for exe in "${mesher[A]}" "${mesher[B]}"; do
  [ -x "$exe" ] || { echo "not an executable: $exe" >&2; exit 1; }
done
work=$build/benchmarks/ab_mesher
mkdir -p "$work"
cp "$top/cases/quickstart/case.toml" "$work/rm1-1M.toml"
sed -e 's/^max_level = 10 .*/max_level = 11/' -e 's/^max_level = 12.*/max_level = 13/' \
    -e '0,/^cell_size = 0.5/s//cell_size = 0.25/' \
    "$top/cases/quickstart/case.toml" > "$work/rm1-3.4M.toml"

grep -qw avx512f /proc/cpuinfo && simd=AVX-512 || { grep -qw avx2 /proc/cpuinfo && simd=AVX2 || simd=baseline; }
echo "ab_mesher: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $simd, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "A = ${mesher[A]}"
echo "B = ${mesher[B]}"

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
declare -A times unions same summary
run() { # X case threads
  local x=$1 name=$2 threads=$3 log t u
  log=$("${mesher[$x]}" "$work/$name.toml" -o "$work/$name-$x.cwm" --threads "$threads" 2>&1) ||
    { echo "$x failed on $name:" >&2; tail -n 3 <<<"$log" >&2; exit 1; }
  t=$(sed -n 's/.*: info: \([0-9.]*\) s, .* cells\/s.*/\1/p' <<<"$log")
  u=$(sed -n 's/.*surface union: [0-9]* shells -> .* in \([0-9.]*\) s$/\1/p' <<<"$log")
  summary[$x,$name]=$(grep -E 'control volumes per multigrid level|cut cells [0-9]+, split|fluid .* \+ body .* = box' <<<"$log" |
    sed 's/^[^:]*: [a-z]*: //')
  times[$x,$name,$threads]+="$t "
  unions[$x,$name,$threads]+="$u "
  printf '  %s %-9s %d thread(s): mesh %6.2f s, union %5.2f s\n' "$x" "$name" "$threads" "$t" "$u"
}
compare() { # case threads
  if cmp -s "$work/$1-A.cwm" "$work/$1-B.cwm"; then same[$1,$2]=yes; else same[$1,$2]=no; fi
  if [ "${summary[A,$1]}" = "${summary[B,$1]}" ]; then same[$1,$2]+=", same summary"
  else same[$1,$2]+=", summaries differ"; fi
}
medians() { tr ' ' '\n' <<<"$1" | grep . | median; }
report() { # case threads rounds
  local ta tb ua ub
  ta=$(medians "${times[A,$1,$2]}"); tb=$(medians "${times[B,$1,$2]}")
  ua=$(medians "${unions[A,$1,$2]}"); ub=$(medians "${unions[B,$1,$2]}")
  printf '%-9s %d thread(s), medians of %d: mesh A %.2f s, B %.2f s, B/A %.3f; union A %.2f s, B %.2f s; same mesh file: %s\n' \
    "$1" "$2" "$3" "$ta" "$tb" "$(awk -v a="$ta" -v b="$tb" 'BEGIN {print b / a}')" "$ua" "$ub" "${same[$1,$2]}"
}

cases=("rm1-1M 1 $rounds" "rm1-1M 2 $rounds")
[ "$rounds_fine" -gt 0 ] && cases+=("rm1-3.4M 2 $rounds_fine")
for c in "${cases[@]}"; do
  read -r name threads n <<<"$c"
  for round in $(seq "$n"); do
    echo "round $round ($name, $threads thread(s))"
    if [ $((round % 2)) = 1 ]; then run A "$name" "$threads"; run B "$name" "$threads"
    else run B "$name" "$threads"; run A "$name" "$threads"; fi
    compare "$name" "$threads"
  done
done
echo "ab_mesher: $simd, load after $(cut -d' ' -f1-3 /proc/loadavg)"
for c in "${cases[@]}"; do
  read -r name threads n <<<"$c"
  report "$name" "$threads" "$n"
done
for name in rm1-1M rm1-3.4M; do
  [ -n "${summary[A,$name]:-}" ] || continue
  echo "$name summary, A:"; sed 's/^/  /' <<<"${summary[A,$name]}"
  [ "${summary[A,$name]}" = "${summary[B,$name]}" ] ||
    { echo "$name summary, B:"; sed 's/^/  /' <<<"${summary[B,$name]}"; }
done
