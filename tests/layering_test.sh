#!/usr/bin/env bash
# layering_test.sh REPO: scripts/check-layering.sh passes on the sources and
# fails, naming the include, on a copy given one include against the order.
set -euo pipefail
repo=$(cd "$1" && pwd)
check=$repo/scripts/check-layering.sh
"$check" "$repo"

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/docs" "$tmp/src"
cp "$repo/docs/ARCHITECTURE.md" "$tmp/docs/"
cp -r "$repo/src/cmotion" "$tmp/src/"
echo '#include "cmotion/pipeline/animate.h"' >> "$tmp/src/cmotion/match/tps.h"
if out=$("$check" "$tmp"); then
  echo "FAIL: an include of pipeline from match passed"; exit 1
fi
grep -q 'src/cmotion/match/tps.h:[0-9]*: #include "cmotion/pipeline/animate.h"' <<< "$out" ||
  { echo "FAIL: the offending include is not named: $out"; exit 1; }
[ "$(wc -l <<< "$out")" -eq 1 ] || { echo "FAIL: more than the one include reported: $out"; exit 1; }
echo "layering: ok"
