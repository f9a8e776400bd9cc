#!/usr/bin/env bash
# The background models on a video with truth (figure-generator people over
# the median of the sample video; docs/notes/segmentation.md), then the
# tracks of the sample video itself.
# Usage: bash scripts/measure-segmentation.sh [BIN]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$top/build/src/cmotion/cmotion}
video=$(bash "$top/scripts/get-sample-data.sh") || { echo "vtest.avi not available: skipped"; exit 0; }
"$bin" measure segmentation --background-video "$video"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for m in median mog2 knn vibe; do
  "$bin" silhouettes --input "$video" --all --list --method "$m" --output "$work/$m" -q
  python3 - "$m" "$work/$m/tracks.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[2]))["tracks"]
runs = sorted(r["longest_clean"][1] - r["longest_clean"][0] + 1 for r in t)
print(f"{sys.argv[1]:7s} {len(t):3d} tracks, clean runs >= 25 frames: {sum(r >= 25 for r in runs)}, "
      f">= 50: {sum(r >= 50 for r in runs)}, median run {runs[len(runs) // 2] if runs else 0}")
PY
done
