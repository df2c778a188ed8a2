#!/bin/sh
# The pipeline summary of a premeshed case (cases/pipeline.mk): reads the products and logs
# under OUT and prints one figure a line.
# usage: pipeline-summary.sh OUT STEPS PAIRS UNIQUE_MESHES OPERATORS [BASE]
# (BASE: the base mesh's name when the others are stored as differences from it)
set -eu
out=$1 steps=$2 pairs=$3 meshes=$4 operators=$5 base=${6:-}

# Total size in bytes of the files matching a pattern (0 if none).
bytes() { find "$out/$1" -maxdepth 1 -name "$2" -type f -exec stat -c %s {} + 2>/dev/null |
          awk '{ s += $1 } END { printf "%d", s }'; }
# Sum of the numbers N in "N WORD" phrases (regex WORD, case-insensitive) over the logs, or "-".
phrase_sum() { cat "$out"/logs/$1 2>/dev/null |
               grep -o -i -E "[0-9]+ ($2)" | awk '{ s += $1; n++ } END { if (n) printf "%d", s; else printf "-" }'; }

mesh_bytes=$(bytes meshes 'step_*.cwm')
op_bytes=$(bytes operators '*.cwo')
cells=$(phrase_sum 'step_*.log' 'control volumes')
nnz=$(phrase_sum 'op_*.log' 'non-?zeros?')
# Swept cells: remap's "swept cells (...): N vanishing, M appearing" lines, or "N swept".
swept=$(cat "$out"/logs/op_*.log 2>/dev/null | grep -i 'swept' |
        grep -o -i -E '[0-9]+ (vanishing|appearing|swept)' |
        awk '{ s += $1; n++ } END { if (n) printf "%d", s; else printf "-" }')

echo "pipeline summary ($out)"
echo "  steps               $steps (pairs $pairs)"
echo "  unique meshes       $meshes"
echo "  operators           $operators"
awk -v m="$mesh_bytes" -v o="$op_bytes" -v s="$steps" -v u="$meshes" -v c="$cells" 'BEGIN {
  printf "  stored              %.1f MB (meshes %.1f MB, operators %.1f MB)\n", (m + o) / 1e6, m / 1e6, o / 1e6
  printf "  bytes per step      %.0f (meshes %.0f, operators %.0f)\n", (m + o) / s, m / s, o / s
  if (c != "-" && u > 0) printf "  cells per mesh      %.0f (mean; %.1f bytes per cell)\n", c / u, m / c
}'
if [ "$nnz" = "-" ]; then
  echo "  operator non-zeros  - (no operator log reports them)"
else
  echo "  operator non-zeros  $nnz (all operators)"
fi
if [ "$swept" = "-" ]; then
  echo "  swept cells / step  - (no operator log reports them)"
else
  awk -v w="$swept" -v p="$pairs" 'BEGIN { printf "  swept cells / step  %.1f (mean over %d pairs; %d in all)\n", w / p, p, w }'
fi
if [ -n "$base" ] && [ -f "$out/meshes/$base.cwm" ]; then
  base_bytes=$(stat -c %s "$out/meshes/$base.cwm")
  find "$out/meshes" -maxdepth 1 -name 'step_*.cwm' ! -name "$base.cwm" -type f -exec stat -c %s {} + 2>/dev/null |
    awk -v b="$base_bytes" '{ s += $1; if ($1 > m) m = $1; n++ } END {
      if (n) printf "  differences         %d meshes, mean %.1f%%, largest %.1f%% of the base (%d bytes)\n", n, 100 * s / n / b, 100 * m / b, b }'
fi
# remap's "built in X s" and "conservation, relative defect per variable: uniform freestream
# a b ...; test field a b ...; worst column c" lines (the defects of --paper-swept-cells too).
cat "$out"/logs/op_*.log 2>/dev/null | grep -o -E 'built in [0-9.]+ s' | awk '{ s += $3; if ($3 > m) m = $3; n++ }
  END { if (n) printf "  operator build      mean %.3f s, largest %.3f s (%d operators)\n", s / n, m, n }'
treatment=$(cat "$out/swept" 2>/dev/null | sed 's/^swept=//')
cat "$out"/logs/op_*.log 2>/dev/null | grep 'conservation, relative defect' |
  sed -e 's/.*uniform freestream//' -e 's/; worst column.*//' -e 's/; test field/ /' |
  awk -v t="${treatment:-conservative}" '{ for (i = 1; i <= NF; i++) { x = $i < 0 ? -$i : $i; if (x > m) m = x } n++ }
    END { if (n) printf "  conservation        largest relative defect of a total %.2e over %d operators (%s swept cells)\n", m, n, t }'
