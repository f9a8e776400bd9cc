#!/usr/bin/env bash
# animate on real photos (OpenCV's sample data, Debian's opencv-doc: the
# person found automatically) driven by a vtest.avi walker and by figure
# motions, --travel 0; per run the self-check's findings (run.json
# self_check: frames flagged, and by kind) and the area change from frame 0
# to frame 1.
# Usage: bash scripts/measure-real-photos.sh [BIN] [KEEP_DIR]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$top/build/src/cmotion/cmotion}
data=/usr/share/doc/opencv-doc/examples/data
[ -f "$data/messi5.jpg" ] || { echo "opencv-doc's photos not installed (apt-get install opencv-doc): skipped"; exit 0; }
video=$(bash "$top/scripts/get-sample-data.sh") || video=
work=${2:-$(mktemp -d)}
[ -n "${2:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
for m in wave walk; do
  [ -d "$work/$m" ] || "$bin" synth --motion "$m" --frames 40 --output "$work/$m" -q
done
printf '%-16s %-6s %7s %5s %5s %6s %6s %6s %6s %8s\n' photo ref frames flag area pieces holes ground edge 'd1 area'
for photo in basketball1.png messi5.jpg; do
  for ref in vtest wave walk; do
    if [ "$ref" = vtest ]; then
      [ -n "$video" ] || continue
      args=(--reference "$video" --reference-range 250-285)
    else
      args=(--reference "$work/$ref")
    fi
    out="$work/${photo%.*}_$ref"
    rm -rf "$out"
    "$bin" animate --image "$data/$photo" "${args[@]}" --travel 0 --output "$out" -q 2>/dev/null
    python3 - "$out/run.json" "$photo" "$ref" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c = r["self_check"]
kinds = {k: 0 for k in ("area", "components", "holes", "ground", "border")}
for f in c["findings"]:
    kinds[f["what"]] += 1
frames = c["frames"]
flagged = len({f["frame"] for f in c["findings"]})
a0, a1 = frames[0]["ours"]["area"], frames[1]["ours"]["area"]
print("%-16s %-6s %7d %5d %5d %6d %6d %6d %6d %+7.0f%%" % (
    sys.argv[2], sys.argv[3], len(frames), flagged, kinds["area"], kinds["components"],
    kinds["holes"], kinds["ground"], kinds["border"], 100.0 * (a1 - a0) / a0))
PY
  done
done
