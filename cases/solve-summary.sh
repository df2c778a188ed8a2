#!/bin/sh
# The summary of a case's dual-time solve (cases/pipeline.mk step 5), from the solver's tables in
# OUT/solve: steps, inner cycles and wall time per step, remaps and their share of the run, the
# periodicity and the averaged loads (averages.csv). Usage: solve-summary.sh OUT
set -eu
out=$1
dir=$out/solve
[ -f "$dir/steps.csv" ] || { echo "solve-summary: $dir/steps.csv is missing" >&2; exit 1; }
echo "solve summary ($dir)"
awk -F, 'NR > 1 { n++; cycles += $3; wall += $5; remap += $6; settled += ($12 == 1);
                  if ($6 > 0) { remaps++; mixed += $11; if ($9 > hi) hi = $9;
                                if (remaps == 1 || $10 < lo) lo = $10 }
                  if ($4 < min || n == 1) min = $4 }
         END { if (n == 0) { print "  no step run"; exit }
               printf "  steps               %d\n", n
               printf "  inner cycles        %.1f per step (fewest orders reached %.2f; %d steps ended by settled loads)\n", cycles / n, min, settled
               printf "  wall time           %.2f s per step, %.1f s in all\n", wall / n, wall
               if (remaps > 0) {
                 printf "  remaps              %d steps, %.3f s each, %.1f%% of the wall time\n", remaps, remap / remaps, 100 * remap / wall
                 printf "  remapped density    %.3g to %.3g of the source field'"'"'s extremes (before mixing; %.0f neighbourhoods mixed a remap)\n", lo, hi, mixed / remaps } }' "$dir/steps.csv"
if [ -f "$dir/averages.csv" ]; then
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) name[i] = $i }
           NR == 2 { printf "  periodic            %s (period %d steps, largest change %.3g)\n",
                            ($4 == 1 ? "yes, since step " $5 : "not yet"), $3, $6
                     printf "  averages over steps %d-%d:", $1, $2
                     for (i = 7; i <= NF; i++) printf " %s %.5f", name[i], $i
                     printf "\n" }' "$dir/averages.csv"
else
  echo "  averages            none (less than one period run)"
fi
