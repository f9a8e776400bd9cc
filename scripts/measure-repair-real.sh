#!/usr/bin/env bash
# repair on real footage: two walkers of vtest.avi (frames 250-285, each
# alone on the square), tracked with `cmotion silhouettes`; gaps of 4, 6
# and 8 frames taken out of one walker's clip, the other walker as the
# reference; every method scored against the walker's own masks there. The
# row "self" is the paper's method with `--reference self` (the walker's own
# motion in the good frames either side of the gap).
# Usage: bash scripts/measure-repair-real.sh [BIN] [KEEP_DIR]
# Prints per gap and method the mean mask IoU of the repaired frames, the
# worst frame and the texture error, then the means over the gaps.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$top/build/src/cmotion/cmotion}
video=$(bash "$top/scripts/get-sample-data.sh") || { echo "vtest.avi not available: skipped"; exit 0; }
work=${2:-$(mktemp -d)}
[ -n "${2:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
# The clip (walking away to the left) and the reference (away to the right).
[ -d "$work/clip" ] || "$bin" silhouettes --input "$video" --method median --track 612,290 --from 250 --to 285 --output "$work/clip" -q
[ -d "$work/ref" ] || "$bin" silhouettes --input "$video" --method median --track 398,280 --from 250 --to 285 --output "$work/ref" -q
methods=${METHODS:-paper self linear flow hold xu2008 ding2007}
printf '%-8s %-7s %7s %7s %8s\n' gap method iou worst texture
for gap in 8-11 14-19 22-29 5-8 26-31; do
  first=${gap%-*} last=${gap#*-}
  d="$work/gap_$gap"
  rm -rf "$d" && mkdir -p "$d/damaged" "$d/truth"
  for f in "$work"/clip/frame_*.png; do
    name=$(basename "$f"); i=$((10#${name:6:4}))
    if [ "$i" -ge "$first" ] && [ "$i" -le "$last" ]; then
      cp "$f" "$work/clip/mask_${name:6:4}.png" "$d/truth/"
    else
      cp "$f" "$work/clip/mask_${name:6:4}.png" "$d/damaged/"
    fi
  done
  for method in $methods; do
    if [ "$method" = self ]; then
      "$bin" repair --video "$d/damaged" --missing "$gap" --reference self --output "$d/$method" -q
    else
      "$bin" repair --video "$d/damaged" --missing "$gap" --reference "$work/ref" --method "$method" \
        --output "$d/$method" -q
    fi
    "$bin" eval --pred "$d/$method" --truth "$d/truth" --json | python3 -c '
import json, sys
e = json.load(sys.stdin)
print("%-8s %-7s %7.4f %7.4f %8.2f" % (sys.argv[1], sys.argv[2], e["mean"]["iou"], e["worst"]["iou"],
      e["mean"]["texture_error"] or 0))' "$gap" "$method"
  done
done | tee "$work/table.txt"
python3 - "$work/table.txt" <<'PY'
import sys
from collections import defaultdict
rows = [l.split() for l in open(sys.argv[1])]
iou, worst = defaultdict(list), defaultdict(lambda: 1.0)
for gap, method, i, w, t in rows:
    iou[method].append(float(i)); worst[method] = min(worst[method], float(w))
for m, v in iou.items():
    print("%-8s %-7s %7.4f %7.4f" % ("all", m, sum(v) / len(v), worst[m]))
PY
