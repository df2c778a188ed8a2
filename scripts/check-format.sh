#!/usr/bin/env bash
# Fails if clang-format would change any tracked C++ file (style of .clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
formatter=${CLANG_FORMAT:-clang-format}
bad=()
while IFS= read -r -d '' f; do
  "$formatter" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files -z -- '*.cpp' '*.hpp' 2>/dev/null || find common mesher remap solver tests -name '*.[ch]pp' -print0)
if [ ${#bad[@]} -gt 0 ]; then
  echo "clang-format would change ${#bad[@]} files (run clang-format -i on them):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "clang-format: all files formatted"
