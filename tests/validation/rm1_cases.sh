# Sourced by the RM-1 validation scripts: case files derived from cases/quickstart/case.toml.
# Needs $top (the repository).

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
      "$top/cases/quickstart/case.toml" > "$dir/case.toml"
  grep -q "max_level = $((10 + s))" "$dir/case.toml" || { echo "rm1_case_at: no body level" >&2; exit 1; }
}
