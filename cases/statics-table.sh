#!/bin/sh
# The sequential statics' table (cases/pipeline.mk step 6): one row per static solve, in the
# order given, from each solve's folder OUT/static/step_NNNN: the time step NNNN, the cycles
# run, the orders the density residual fell (history.csv, first against last cycle) and the
# solve's wall time, then the
# final row of its forces.csv without its first column (the cycle): time, the attitude
# columns, the loads in the dynamic run's reporting frame, per component.
# Usage: statics-table.sh FOLDER...
set -eu
[ $# -gt 0 ] || { echo "statics-table: no static solve folder given" >&2; exit 1; }
first=1
for dir in "$@"; do
  for f in forces.csv history.csv; do
    [ -f "$dir/$f" ] || { echo "statics-table: $dir/$f is missing" >&2; exit 1; }
  done
  step=${dir##*/step_}
  # "orders,wall_s" of the solve, from its history (cycle, wall_s, res_rho, ...).
  history=$(awk -F, 'NR == 2 { first = $3 } NR > 1 { last = $3; wall = $2 }
                     END { if (first > 0 && last > 0) printf "%.3f,%s", log(first / last) / log(10), wall
                           else printf "nan,%s", wall }' "$dir/history.csv")
  awk -F, -v OFS=, -v step="$(expr "$step" + 0)" -v history="$history" -v header=$first '
    NR == 1 { if (header) { $1 = "orders,wall_s"; print "step,cycles," $0 }; next }
    { last = $0 }
    END { n = split(last, v, ","); row = step "," v[1] "," history
          for (i = 2; i <= n; i++) row = row "," v[i]
          print row }' "$dir/forces.csv"
  first=0
done
