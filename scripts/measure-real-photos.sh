#!/usr/bin/env bash
# animate on real photos (OpenCV's sample data, Debian's opencv-doc: the
# person found automatically) driven by two vtest.avi walkers (one seen from
# the side, one from behind) and by figure motions, --travel 0; per run the
# self-check's findings (run.json self_check: frames flagged, and by kind),
# the area change from frame 0
# to frame 1, and the share of the photo's outline matched beyond the
# lever's limits (run.json outline_match).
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
# basketball1's man drawn by hand (scripts/data/basketball1-person.txt): a
# mask to score the automatic cut against, and to animate with.
python3 - "$top/scripts/data/basketball1-person.txt" "$work/hand.png" <<'PY'
import struct, sys, zlib
pts = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
w, h = 640, 480
rows = []
for y in range(h):
    yc, xs = y + 0.5, []
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        if (y0 <= yc) != (y1 <= yc):
            xs.append(x0 + (yc - y0) * (x1 - x0) / (y1 - y0))
    xs.sort()
    row = bytearray(w)
    for a, b in zip(xs[0::2], xs[1::2]):
        for x in range(max(0, int(a + 0.5)), min(w, int(b + 0.5))):
            row[x] = 255
    rows.append(b"\0" + bytes(row))
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(b"".join(rows))) + chunk(b"IEND", b"")
open(sys.argv[2], "wb").write(png)
PY
"$bin" animate --image "$data/basketball1.png" --reference "$work/wave" --frames 2 --output "$work/cut" \
  --save-mask "$work/auto.png" -q 2>/dev/null
mkdir -p "$work/evp" "$work/evt"
cp "$work/auto.png" "$work/evp/mask_0000.png" && cp "$work/hand.png" "$work/evt/mask_0000.png"
"$bin" eval --pred "$work/evp" --truth "$work/evt" --json | python3 -c 'import json,sys; s = json.load(sys.stdin); print("basketball1, the automatic cut against the hand-drawn mask: IoU %.3f" % s["mean"]["iou"])' 
printf '%-22s %-6s %7s %5s %5s %6s %6s %6s %6s %8s %8s\n' photo ref frames flag area pieces holes ground edge 'd1 area' outline
for photo in basketball1.png messi5.jpg hand; do
  mask=()
  if [ "$photo" = hand ]; then photo=basketball1.png; mask=(--mask "$work/hand.png"); fi
  for ref in vtside vtback wave walk; do
    if [ "$ref" = vtside ]; then
      # a walker seen from the side, turning towards the camera
      [ -n "$video" ] || continue
      args=(--reference "$video" --reference-range 250-285)
    elif [ "$ref" = vtback ]; then
      # a walker seen from behind, going away (the front-facing man's view)
      [ -n "$video" ] || continue
      args=(--reference "$video" --reference-range 43-83 --track-id 3)
    else
      args=(--reference "$work/$ref")
    fi
    out="$work/${photo%.*}${mask:+_hand}_$ref"
    rm -rf "$out"
    "$bin" animate --image "$data/$photo" "${mask[@]}" "${args[@]}" --travel 0 --output "$out" -q 2>/dev/null
    python3 - "$out/run.json" "$photo${mask:+ (hand)}" "$ref" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c = r["self_check"]
kinds = {k: 0 for k in ("area", "components", "holes", "ground", "border")}
for f in c["findings"]:
    kinds[f["what"]] += 1
frames = c["frames"]
flagged = len({f["frame"] for f in c["findings"]})
a0, a1 = frames[0]["ours"]["area"], frames[1]["ours"]["area"]
print("%-22s %-6s %7d %5d %5d %6d %6d %6d %6d %+7.0f%% %8.2f" % (
    sys.argv[2], sys.argv[3], len(frames), flagged, kinds["area"], kinds["components"],
    kinds["holes"], kinds["ground"], kinds["border"], 100.0 * (a1 - a0) / a0,
    r["outline_match"]["beyond_lever_limits"]))
PY
  done
done
