#!/usr/bin/env bash
# Measures `cmotion animate` on the figure generator's truth: the adult body
# performs each motion (the reference); each other body's frame 0 is the
# photo; the truth is that body performing the same joint angles, moved by
# the adult's root motion times the height ratio (synth --root-from adult).
# Prints mask IoU (mean and worst frame) and texture error per case, with the
# `hold` baseline (the photo unchanged). Usage: measure-animate.sh [BIN] [FRAMES]
set -euo pipefail
# Extra `cmotion animate` flags: ANIMATE_FLAGS="--synthesis displacement" …
ANIMATE_FLAGS=${ANIMATE_FLAGS:-}
bin=${1:-build/src/cmotion/cmotion}
frames=${2:-24}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-12s %-12s %8s %8s %8s %9s %9s\n' motion body iou worst texture hold_iou hold_worst | tee "$work/table"
for motion in walk run wave jumpingjack squat kick bend; do
  "$bin" synth --motion "$motion" --body adult --frames "$frames" --travel 0.5 --background plain \
    --output "$work/ref" -q
  for body in tall-slim stocky child long-legged; do
    "$bin" synth --motion "$motion" --body "$body" --root-from adult --frames "$frames" --travel 0.5 \
      --output "$work/truth" -q
    "$bin" animate --image "$work/truth/frame_0000.png" --mask "$work/truth/mask_0000.png" \
      --reference "$work/ref" --output "$work/pred" -q $ANIMATE_FLAGS
    mkdir -p "$work/hold"
    for ((t = 0; t < frames; t++)); do cp "$work/truth/mask_0000.png" "$(printf '%s/hold/mask_%04d.png' "$work" "$t")"; done
    "$bin" eval --pred "$work/pred" --truth "$work/truth" --json >"$work/e.json"
    "$bin" eval --pred "$work/hold" --truth "$work/truth" --json >"$work/h.json"
    python3 - "$motion" "$body" "$work/e.json" "$work/h.json" <<'PY' | tee -a "$work/table"
import json, sys
e = json.load(open(sys.argv[3])); h = json.load(open(sys.argv[4]))
worst = min(f["iou"] for f in e["frames"]); hworst = min(f["iou"] for f in h["frames"])
tex = e["mean"]["texture_error"]
print("%-12s %-12s %8.3f %8.3f %8.2f %9.3f %9.3f" % (sys.argv[1], sys.argv[2], e["mean"]["iou"], worst,
      tex if tex is not None else float("nan"), h["mean"]["iou"], hworst))
PY
    rm -rf "$work/hold"
  done
done
awk 'NR > 1 { iou += $3; tex += $5; hold += $6; n++; if (worst == "" || $4 < worst) { worst = $4; at = $1 " " $2 } }
     END { printf "all %d cases: mean IoU %.3f, worst frame %.3f (%s), texture error %.2f, hold %.3f\n",
                   n, iou / n, worst, at, tex / n, hold / n }' "$work/table"
