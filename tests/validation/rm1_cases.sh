# Sourced by the RM-1 validation scripts: case files derived from cases/quickstart/case.toml.
# Needs $top (the repository) and $build (the build folder).

# validation_work NAME: fails unless the mesher and solver are built; sets work (the scratch
# folder BUILD/validation/NAME, created) and csv (BUILD/validation/NAME.csv).
validation_work() {
  local exe
  for exe in mesher solver; do
    [ -x "$build/bin/$exe" ] || { echo "build first: $build/bin/$exe is missing" >&2; exit 1; }
  done
  work=$build/validation/$1
  mkdir -p "$work"
  csv=$build/validation/$1.csv
}

# write_if_changed FILE: stdin into FILE, unless FILE already holds exactly that (so a case
# file stays older than the mesh built from it and the mesh is reused).
write_if_changed() {
  local tmp
  tmp=$(mktemp)
  cat > "$tmp"
  cmp -s "$tmp" "$1" || cat "$tmp" > "$1"
  rm -f "$tmp"
}

# rm1_case_at SHIFT FOLDER: the quickstart case with every refinement (body, canards, bow-shock
# cone, vortex shell) moved by SHIFT levels (-1: 0.31M cells, 0: 0.97M, 1: 3.86M), written to
# FOLDER/case.toml with its output folder ".".
rm1_case_at() {
  local s=$1 dir=$2 f
  f=$(awk -v s="$s" 'BEGIN { print 2 ^ s }')
  mkdir -p "$dir"
  sed -e "s/^max_level = 10 .*/max_level = $((10 + s))/" \
      -e "s/^max_level = 12.*/max_level = $((12 + s))/" \
      -e "s/^cell_size = 0.5\$/cell_size = $(awk -v f="$f" 'BEGIN { print 0.5 / f }')/" \
      -e "s/^cell_size = 0.125\$/cell_size = $(awk -v f="$f" 'BEGIN { print 0.125 / f }')/" \
      -e 's/^folder = "out"/folder = "."/' \
      "$top/cases/quickstart/case.toml" | write_if_changed "$dir/case.toml"
  grep -q "max_level = $((10 + s))" "$dir/case.toml" || { echo "rm1_case_at: no body level" >&2; exit 1; }
}

# solver_run_figures FOLDER COLUMNS: from FOLDER's solver.log and forces.csv, one CSV fragment
# "control volumes,orders,v1,v2,..." with the final row's values of the forces.csv COLUMNS
# (space-separated names).
solver_run_figures() {
  local dir=$1 columns=$2 cells orders values
  cells=$(sed -n 's/.*solver: \([0-9]*\) cells.*/\1/p' "$dir/solver.log" | head -n 1)
  orders=$(sed -n 's/.*residual down \([0-9.]*\) orders.*/\1/p' "$dir/solver.log" | tail -n 1)
  values=$(awk -F, -v want="$columns" '
    NR == 1 { for (i = 1; i <= NF; ++i) at[$i] = i; next }
    { last = $0 }
    END { split(last, v, ","); k = split(want, w, " "); s = ""
          for (j = 1; j <= k; ++j) s = s (j > 1 ? "," : "") v[at[w[j]]]; print s }' "$dir/forces.csv")
  echo "$cells,$orders,$values"
}

# rm1_roll_one_level_lower: cases/rm1-roll's case text with every max_level one lower and the
# vortex box's cells doubled (0.40M control volumes instead of 1.0M), on stdout; fails if a
# level was left unlowered. Shared by benchmarks/unsteady_rm1.sh (0.3m) and
# tests/validation/rm1_roll_lag.sh (MESH=0.3m).
rm1_roll_one_level_lower() {
  local text
  text=$(sed -e 's/^max_level = 10 /max_level = 9  /' -e 's/^max_level = 12\b/max_level = 11/' \
             -e 's/^cell_size = 0.125/cell_size = 0.25/' "$top/cases/rm1-roll/case.toml")
  if grep -q "^max_level = 1[02]" <<<"$text" || ! grep -q "^cell_size = 0.25" <<<"$text"; then
    echo "rm1_roll_one_level_lower: a level or the vortex box left unchanged" >&2
    return 1
  fi
  printf '%s\n' "$text"
}
