#!/usr/bin/env bash
# Measures `cmotion animate` on the figure generator's truth: the adult body
# performs each motion (the reference); each other body's frame 0 is the
# photo. Frame 0 of the output is the photo itself, so it is left out of
# every score (frames 1..FRAMES-1). Two readings of the truth, side by side:
#   root:  that body performing the same joint angles, moved by the adult's
#          root motion times the height ratio (synth --root-from adult): the
#          method's own rule for the travel;
#   own:   that body performing the motion with its own grounded root
#          motion (synth without --root-from): how that body would move.
# Prints mask IoU (mean and worst frame) and texture error per case against
# the root truth, the IoU against the own truth, and the two baselines
# against the root truth: `hold` (the photo unchanged) and displacement
# transfer (`--synthesis displacement`, each photo point moved by its
# partner's displacement times the height ratio, everything else the same;
# skipped with BASELINE=0). Usage: measure-animate.sh [BIN] [FRAMES]
set -euo pipefail
# Extra `cmotion animate` flags: ANIMATE_FLAGS="--synthesis displacement" …
ANIMATE_FLAGS=${ANIMATE_FLAGS:-}
BASELINE=${BASELINE:-1}
bin=${1:-build/src/cmotion/cmotion}
frames=${2:-24}
scored="1-$((frames - 1))"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-12s %-12s %8s %8s %8s %8s %9s %9s %9s %9s\n' motion body iou worst texture own_iou \
  hold_iou hold_worst disp_iou disp_worst | tee "$work/table"
# animate_case OUT [FLAGS…]: the truth's frame 0 animated by the reference
# into OUT, scored against both truths into OUT.json and OUT.own.json.
animate_case() {
  local out=$1
  shift
  "$bin" animate --image "$work/truth/frame_0000.png" --mask "$work/truth/mask_0000.png" \
    --reference "$work/ref" --output "$out" -q $ANIMATE_FLAGS "$@"
  "$bin" eval --pred "$out" --truth "$work/truth" --frames "$scored" --json >"$out.json"
  "$bin" eval --pred "$out" --truth "$work/own" --frames "$scored" --json >"$out.own.json"
  rm -rf "$out"
}
for motion in walk run wave jumpingjack squat kick bend; do
  "$bin" synth --motion "$motion" --body adult --frames "$frames" --travel 0.5 --background plain \
    --output "$work/ref" -q
  for body in tall-slim stocky child long-legged; do
    "$bin" synth --motion "$motion" --body "$body" --root-from adult --frames "$frames" --travel 0.5 \
      --output "$work/truth" -q
    "$bin" synth --motion "$motion" --body "$body" --frames "$frames" --travel 0.5 \
      --output "$work/own" -q
    animate_case "$work/e"
    mkdir -p "$work/hold"
    for ((t = 0; t < frames; t++)); do cp "$work/truth/mask_0000.png" "$(printf '%s/hold/mask_%04d.png' "$work" "$t")"; done
    "$bin" eval --pred "$work/hold" --truth "$work/truth" --frames "$scored" --json >"$work/h.json"
    if [[ $BASELINE != 0 ]]; then
      animate_case "$work/d" --synthesis displacement
    else
      echo null >"$work/d.json"
    fi
    python3 - "$motion" "$body" "$work/e.json" "$work/e.own.json" "$work/h.json" "$work/d.json" <<'PY' | tee -a "$work/table"
import json, sys
e = json.load(open(sys.argv[3])); o = json.load(open(sys.argv[4]))
h = json.load(open(sys.argv[5])); d = json.load(open(sys.argv[6]))
worst = min(f["iou"] for f in e["frames"]); hworst = min(f["iou"] for f in h["frames"])
tex = e["mean"]["texture_error"]
diou, dworst = (d["mean"]["iou"], min(f["iou"] for f in d["frames"])) if d else (float("nan"),) * 2
print("%-12s %-12s %8.3f %8.3f %8.2f %8.3f %9.3f %9.3f %9.3f %9.3f" % (sys.argv[1], sys.argv[2],
      e["mean"]["iou"], worst, tex if tex is not None else float("nan"), o["mean"]["iou"],
      h["mean"]["iou"], hworst, diou, dworst))
PY
    rm -rf "$work/hold"
  done
done
awk 'NR > 1 { iou += $3; tex += $5; own += $6; hold += $7; n++; if ($9 != "nan") { disp += $9; nd++ }
              if (worst == "" || $4 < worst) { worst = $4; at = $1 " " $2 } }
     END { printf "all %d cases, frames 1-%d: mean IoU %.4f against the root truth, %.4f against the own truth; worst frame %.3f (%s), texture error %.2f, hold %.3f",
                   n, '"$frames"' - 1, iou / n, own / n, worst, at, tex / n, hold / n
           if (nd == n) printf ", displacement %.4f (margin %+.4f)", disp / n, (iou - disp) / n
           printf "\n" }' "$work/table"
