#!/usr/bin/env bash
# A/B timing of two solver binaries, alternated so that both see the same machine: the shared
# 2-core machine's own speed moves single runs by 20% within an hour, so a speed-up is only
# believable as the ratio of medians of interleaved runs. Each round runs A then B (then B then
# A on the next round) on
#   naca  NACA 0012 M 0.8 (the multigrid test's case, tests/data/solver/naca0012_m08.toml, 5.5k
#         cells) to convergence on 1 thread: wall time of the solve;
#   rm1   the RM-1 quickstart mesh (cases/quickstart, about 1M cells): CYCLES W-cycles on 2
#         threads: the solver's own "s per cycle" figure.
# Prints each run, the medians, B's time over A's, and whether the two give the same final
# loads to the digits the solver prints (a change that should not move results must not).
#   [CARTWHEEL_BUILD_DIR=DIR] benchmarks/ab_solver.sh A_SOLVER B_SOLVER [ROUNDS] [CYCLES]
# (defaults: 3 rounds, 6 W-cycles). The meshes are built by BUILD/bin/mesher, once.
set -euo pipefail
usage="usage: benchmarks/ab_solver.sh A_SOLVER B_SOLVER [ROUNDS] [CYCLES]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
top=$(cd "$(dirname "$0")/.." && pwd)
build=${CARTWHEEL_BUILD_DIR:-$top/build}
mesher=$build/bin/mesher
declare -A solver=([A]=$1 [B]=$2)
rounds=${3:-3}
cycles=${4:-6}
for exe in "$mesher" "${solver[A]}" "${solver[B]}"; do
  [ -x "$exe" ] || { echo "not an executable: $exe" >&2; exit 1; }
done
work=$build/benchmarks/ab_solver
mkdir -p "$work"

# The case files are rewritten only when their text changes, so the meshes are reused.
. "$top/tests/validation/rm1_cases.sh" # write_if_changed
{ cat "$top/tests/data/solver/naca0012_m08.toml"; printf '[output]\nvtk_volume = false\nvtk_surface = false\n'; } |
  write_if_changed "$work/naca.toml"
sed -e 's/^folder = "out"/folder = "."\nvtk_volume = false\nvtk_surface = false/' \
  "$top/cases/quickstart/case.toml" | write_if_changed "$work/rm1.toml"
for c in naca rm1; do
  [ "$work/$c.cwm" -nt "$mesher" ] && [ "$work/$c.cwm" -nt "$work/$c.toml" ] ||
    { echo "meshing $c ..."; "$mesher" -q "$work/$c.toml" -o "$work/$c.cwm"; }
done

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
declare -A naca_times rm1_times loads
run() { # X (A or B)
  local x=$1 t0 t1 log
  t0=$(now)
  log=$("${solver[$x]}" "$work/naca.toml" --mesh "$work/naca.cwm" -o "$work/out-$x" --threads 1 2>&1) ||
    { echo "$x failed on naca:" >&2; tail -n 3 <<<"$log" >&2; exit 1; }
  t1=$(now)
  local naca rm1
  naca=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')
  loads[$x]="naca: $(grep -o 'loads: .*' <<<"$log" | tail -n 1)"
  log=$("${solver[$x]}" "$work/rm1.toml" --mesh "$work/rm1.cwm" -o "$work/out-$x" --threads 2 \
        --cycles "$cycles" 2>&1) || { echo "$x failed on rm1:" >&2; tail -n 3 <<<"$log" >&2; exit 1; }
  rm1=$(sed -n 's/.*cost: \([0-9.]*\) s per cycle.*/\1/p' <<<"$log")
  loads[$x]+=$'\n'"rm1:  $(grep -o 'loads: .*' <<<"$log" | tail -n 1)"
  naca_times[$x]+="$naca "
  rm1_times[$x]+="$rm1 "
  printf '  %s: naca %7.3f s (1 thread), rm1 %7.3f s per W-cycle (2 threads)\n' "$x" "$naca" "$rm1"
}

echo "A = ${solver[A]}"
echo "B = ${solver[B]}"
for round in $(seq "$rounds"); do
  echo "round $round"
  if [ $((round % 2)) = 1 ]; then run A; run B; else run B; run A; fi
done
medians() { tr ' ' '\n' <<<"$1" | grep . | median; }
na=$(medians "${naca_times[A]}"); nb=$(medians "${naca_times[B]}")
ra=$(medians "${rm1_times[A]}"); rb=$(medians "${rm1_times[B]}")
echo "medians of $rounds: naca A $na s, B $nb s, B/A $(awk -v a="$na" -v b="$nb" 'BEGIN {printf "%.3f", b / a}')"
echo "                 rm1  A $ra s, B $rb s, B/A $(awk -v a="$ra" -v b="$rb" 'BEGIN {printf "%.3f", b / a}')"
if [ "${loads[A]}" = "${loads[B]}" ]; then
  echo "final loads: the same to the digits printed"
else
  echo "final loads differ:"
  echo "A ${loads[A]}"
  echo "B ${loads[B]}"
fi
