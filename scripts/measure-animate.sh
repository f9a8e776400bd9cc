#!/usr/bin/env bash
# Measures `cmotion animate` on the figure generator's truth: the adult body
# performs each motion (the reference); each other body's frame 0 is the
# photo; the truth is that body performing the same joint angles, moved by
# the adult's root motion times the height ratio (synth --root-from adult).
# Prints mask IoU (mean and worst frame) and texture error per case, with the
# two baselines: `hold` (the photo unchanged) and displacement transfer
# (`--synthesis displacement`, each photo point moved by its partner's
# displacement times the height ratio, everything else the same; skipped
# with BASELINE=0). Usage: measure-animate.sh [BIN] [FRAMES]
set -euo pipefail
# Extra `cmotion animate` flags: ANIMATE_FLAGS="--synthesis displacement" …
ANIMATE_FLAGS=${ANIMATE_FLAGS:-}
BASELINE=${BASELINE:-1}
bin=${1:-build/src/cmotion/cmotion}
frames=${2:-24}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-12s %-12s %8s %8s %8s %9s %9s %9s %9s\n' motion body iou worst texture hold_iou hold_worst \
  disp_iou disp_worst | tee "$work/table"
# animate_case OUT [FLAGS…]: the truth's frame 0 animated by the reference
# into OUT, scored against the truth into OUT.json.
animate_case() {
  local out=$1
  shift
  "$bin" animate --image "$work/truth/frame_0000.png" --mask "$work/truth/mask_0000.png" \
    --reference "$work/ref" --output "$out" -q $ANIMATE_FLAGS "$@"
  "$bin" eval --pred "$out" --truth "$work/truth" --json >"$out.json"
  rm -rf "$out"
}
for motion in walk run wave jumpingjack squat kick bend; do
  "$bin" synth --motion "$motion" --body adult --frames "$frames" --travel 0.5 --background plain \
    --output "$work/ref" -q
  for body in tall-slim stocky child long-legged; do
    "$bin" synth --motion "$motion" --body "$body" --root-from adult --frames "$frames" --travel 0.5 \
      --output "$work/truth" -q
    animate_case "$work/e"
    mkdir -p "$work/hold"
    for ((t = 0; t < frames; t++)); do cp "$work/truth/mask_0000.png" "$(printf '%s/hold/mask_%04d.png' "$work" "$t")"; done
    "$bin" eval --pred "$work/hold" --truth "$work/truth" --json >"$work/h.json"
    if [[ $BASELINE != 0 ]]; then
      animate_case "$work/d" --synthesis displacement
    else
      echo null >"$work/d.json"
    fi
    python3 - "$motion" "$body" "$work/e.json" "$work/h.json" "$work/d.json" <<'PY' | tee -a "$work/table"
import json, sys
e = json.load(open(sys.argv[3])); h = json.load(open(sys.argv[4])); d = json.load(open(sys.argv[5]))
worst = min(f["iou"] for f in e["frames"]); hworst = min(f["iou"] for f in h["frames"])
tex = e["mean"]["texture_error"]
diou, dworst = (d["mean"]["iou"], min(f["iou"] for f in d["frames"])) if d else (float("nan"),) * 2
print("%-12s %-12s %8.3f %8.3f %8.2f %9.3f %9.3f %9.3f %9.3f" % (sys.argv[1], sys.argv[2],
      e["mean"]["iou"], worst, tex if tex is not None else float("nan"), h["mean"]["iou"], hworst,
      diou, dworst))
PY
    rm -rf "$work/hold"
  done
done
awk 'NR > 1 { iou += $3; tex += $5; hold += $6; n++; if ($8 != "nan") { disp += $8; nd++ }
              if (worst == "" || $4 < worst) { worst = $4; at = $1 " " $2 } }
     END { printf "all %d cases: mean IoU %.4f, worst frame %.3f (%s), texture error %.2f, hold %.3f",
                   n, iou / n, worst, at, tex / n, hold / n
           if (nd == n) printf ", displacement %.4f (margin %+.4f)", disp / n, (iou - disp) / n
           printf "\n" }' "$work/table"
