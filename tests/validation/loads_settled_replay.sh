#!/usr/bin/env bash
# When would [time] loads_window = N, loads_tolerance = T have stopped a finished steady run?
# Replays the solver's criterion (solver/loads/loads_window.hpp: every total load coefficient
# spans at most T over the last N cycles) on the run's forces.csv, for each N,T pair given,
# and prints the cycle it would have stopped at (or "-") and how far its loads were then from
# the run's last row. This is how docs/solver.md ("Stopping on settled loads") chose its
# figures from the RM-1 adaptation runs; use it to pick N and T for a family of cases.
#   tests/validation/loads_settled_replay.sh FORCES.csv N,T [N,T ...]
# e.g. tests/validation/loads_settled_replay.sh out/forces.csv 25,3e-4 50,1e-4
set -euo pipefail
usage="usage: tests/validation/loads_settled_replay.sh FORCES.csv N,T [N,T ...]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
forces=$1
shift
[ -r "$forces" ] || { echo "cannot read $forces" >&2; exit 1; }
for pair in "$@"; do
  [[ $pair =~ ^[0-9]+,[0-9.eE+-]+$ ]] || { echo "not N,T: $pair" >&2; echo "$usage" >&2; exit 2; }
  awk -F, -v window="${pair%,*}" -v tolerance="${pair#*,}" '
    NR == 1 { # the totals: the load columns without a component suffix
      for (i = 1; i <= NF; ++i)
        if ($i ~ /^(CA|CN|CY|Cl|Cm|Cn|CL|CD)$/) column[++columns] = i
      if (columns == 0) { print "no load columns in " FILENAME > "/dev/stderr"; exit 1 }
      next
    }
    {
      ++rows
      for (j = 1; j <= columns; ++j) value[rows, j] = $column[j] + 0
      cycle[rows] = $1
      if (stopped || rows < window) next
      settled = 1
      for (j = 1; j <= columns && settled; ++j) {
        low = high = value[rows, j]
        for (r = rows - window + 1; r <= rows; ++r) {
          if (value[r, j] < low) low = value[r, j]
          if (value[r, j] > high) high = value[r, j]
        }
        if (high - low > tolerance) settled = 0
      }
      if (settled) stopped = rows
    }
    END {
      if (!stopped) { printf "N %d, T %g: not settled in %d cycles\n", window, tolerance, rows; exit }
      worst = 0
      for (j = 1; j <= columns; ++j) {
        d = value[stopped, j] - value[rows, j]
        if (d < 0) d = -d
        if (d > worst) worst = d
      }
      printf "N %d, T %g: settled at cycle %d of %d, loads within %.2g of the last row\n",
             window, tolerance, cycle[stopped], cycle[rows], worst
    }' "$forces"
done
