#!/usr/bin/env bash
# check-layering.sh [ROOT]: every `#include "cmotion/MODULE/..."` in the sources
# goes down the order of the layers that docs/ARCHITECTURE.md states.
#
# The order is read from the line of docs/ARCHITECTURE.md that starts with
# "Order of the layers:", levels separated by "→" and the modules of one level
# by ",": a module may include its own headers and those of any lower level,
# never one of its own level or above. The rows of the module table there must
# follow the same order. Sources are src/cmotion/MODULE/** (tests, *_test.cc,
# are left out: they link into one binary and use the figure generator and the
# metrics as fixtures) and bench/*.cc, which sit with exe.
#
# Run: scripts/check-layering.sh        (ctest runs it as `layering`)
# Prints each include against the order and exits 1, or prints nothing, exit 0.
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
doc=$root/docs/ARCHITECTURE.md
me=$(basename "$0")

order=$(grep -m1 '^Order of the layers:' "$doc" | sed 's/^Order of the layers://') || {
  echo "$me: $doc: no line starting with 'Order of the layers:'" >&2; exit 1; }

# MODULE LEVEL, one a line.
levels=$(echo "$order" | awk -F'→' '{
  for (i = 1; i <= NF; ++i) {
    n = split($i, mods, ",")
    for (j = 1; j <= n; ++j) { m = mods[j]; gsub(/[ `.]/, "", m); if (m != "") print m, i }
  }
}')
declare -A level
while read -r m l; do level[$m]=$l; done <<< "$levels"
level_of() { echo "${level[$1]:-}"; }

status=0
fail() { echo "$me: $*"; status=1; }

# Every module directory has a level, and every level names a directory.
for dir in "$root"/src/cmotion/*/; do
  m=$(basename "$dir")
  [ -n "$(level_of "$m")" ] || fail "src/cmotion/$m/ is not in docs/ARCHITECTURE.md's order of the layers"
done
for m in $(echo "$levels" | awk '{ print $1 }'); do
  [ -d "$root/src/cmotion/$m" ] || fail "docs/ARCHITECTURE.md's order names '$m', which has no src/cmotion/$m/"
done

# The module table (rows "| `m/` | ...") lists the modules in that order.
prev=0; prev_m=
while read -r m; do
  l=$(level_of "$m")
  [ -n "$l" ] || { fail "docs/ARCHITECTURE.md's table lists '$m/', which is not in the order of the layers"; continue; }
  [ "$l" -ge "$prev" ] || fail "docs/ARCHITECTURE.md's table lists '$m/' after '$prev_m/', against the order of the layers"
  prev=$l; prev_m=$m
done < <(grep -oE '^\| `[a-z_]+/`' "$doc" | sed -E 's/^\| `([a-z_]+)\/`/\1/')

# The includes.
check_file() {  # FILE MODULE
  local file=$1 m=$2 l=${level[$2]:-0} line inc rest target tl
  while IFS=: read -r line inc; do
    rest=${inc#cmotion/}
    [[ $rest == */* ]] || continue  # cmotion/version.h, generated
    target=${rest%%/*}
    [ "$target" != "$m" ] || continue
    tl=${level[$target]:-}
    if [ -z "$tl" ] || [ "$tl" -ge "$l" ]; then
      fail "${file#"$root"/}:$line: #include \"$inc\": $m may not include $target (order: $(echo "$order" | sed 's/^ *//'))"
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"cmotion/' "$file" |
           sed -E 's/^([0-9]+):.*"(cmotion\/[^"]+)".*/\1:\2/')
}
while IFS= read -r -d '' file; do
  rel=${file#"$root"/src/cmotion/}
  [ -n "${level[${rel%%/*}]:-}" ] || continue  # reported above
  check_file "$file" "${rel%%/*}"
done < <(find "$root/src/cmotion" -mindepth 2 \( -name '*.h' -o -name '*.cc' \) ! -name '*_test.cc' -print0 | sort -z)
if [ -d "$root/bench" ]; then
  while IFS= read -r -d '' file; do check_file "$file" exe; done < <(find "$root/bench" -name '*.cc' -print0 | sort -z)
fi
exit $status
