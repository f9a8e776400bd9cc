#!/usr/bin/env bash
# End-to-end tests of the cmotion binary: determinism of synth, eval's exact
# values, and bad input: exit status 2, one line on stderr, nothing written.
set -u
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# json_ok FILE... -- EXPR...: the JSON checks (tests/json_ok.sh).
source "$(dirname "$0")/json_ok.sh"

# expect_bad_input NAME OUTPUT_PATH -- command...: exit 2, exactly one line on
# stderr naming the problem, and OUTPUT_PATH not created.
expect_bad_input() {
  local name=$1 out=$2
  shift 3
  local err="$work/stderr"
  "$@" >/dev/null 2>"$err"
  local rc=$?
  local lines
  lines=$(wc -l <"$err")
  if [ "$rc" -ne 2 ]; then fail "$name: exit $rc, expected 2 ($(head -c 300 "$err"))"; return; fi
  if [ "$lines" -ne 1 ]; then fail "$name: $lines lines on stderr, expected 1:"; cat "$err"; return; fi
  if [ -n "$out" ] && [ -e "$out" ]; then fail "$name: left $out behind"; return; fi
  if ls -a "$work" | grep -q '\.tmp-'; then fail "$name: left a temporary"; return; fi
  pass
}

# --- synth is deterministic ---------------------------------------------------
"$bin" synth --motion walk --body stocky --frames 40 --output "$work/a" -q || fail "synth a"
"$bin" synth --motion walk --body stocky --frames 40 --output "$work/b" -q || fail "synth b"
if diff -r "$work/a" "$work/b" >/dev/null; then pass; else fail "synth twice differs"; fi
n=$(ls "$work/a" | grep -c '^frame_')
[ "$n" -eq 40 ] && pass || fail "synth wrote $n frames, expected 40"
n=$(ls "$work/a" | grep -c '^parts_')
[ "$n" -eq 40 ] && pass || fail "synth wrote $n part labels, expected 40"
[ -f "$work/a/meta.json" ] && pass || fail "no meta.json"

# --- eval --------------------------------------------------------------------
out=$("$bin" eval --pred "$work/a" --truth "$work/b" --json) || fail "eval identical"
printf '%s' "$out" | json_ok - -- 'j["mean"]["iou"] == 1.0' && pass || fail "eval of identical folders: iou"
printf '%s' "$out" | json_ok - -- 'j["mean"]["texture_error"] == 0.0' && pass || fail "eval of identical folders: texture error"

# A known shift: truth = 30x40 rectangle, prediction shifted by 6 px:
# IoU = 24/36, Dice = 24/30.
mkdir -p "$work/pt" "$work/pp"
python3 - "$work" <<'PY'
import sys, zlib, struct
def png(path, w, h, on):
    raw = b''.join(b'\x00' + bytes(255 if on(x, y) else 0 for x in range(w)) for y in range(h))
    def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 0, 0, 0, 0)) \
        + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
    open(path, 'wb').write(data)
w = sys.argv[1]
png(w + '/pt/mask_0000.png', 100, 80, lambda x, y: 10 <= x < 40 and 10 <= y < 50)
png(w + '/pp/mask_0000.png', 100, 80, lambda x, y: 16 <= x < 46 and 10 <= y < 50)
PY
out=$("$bin" eval --pred "$work/pp" --truth "$work/pt" --json) || fail "eval shifted"
printf '%s' "$out" | json_ok - -- 'abs(j["mean"]["iou"] - 24/36) < 1e-12' 'abs(j["mean"]["dice"] - 24/30) < 1e-12' \
  && pass || fail "eval of a shifted mask: $out"

# --frames scores the frames named only: a against a copy of b whose frame 0
# is a's frame 20 (another pose): every frame but 0 is identical.
mkdir -p "$work/b20" && cp "$work"/b/*.png "$work/b20/" && cp "$work/a/mask_0020.png" "$work/b20/mask_0000.png"
"$bin" eval --pred "$work/a" --truth "$work/b20" --json | json_ok - -- 'j["mean"]["iou"] < 1' \
  && "$bin" eval --pred "$work/a" --truth "$work/b20" --frames 1-39 --json \
     | json_ok - -- 'j["mean"]["iou"] == 1' 'len(j["frames"]) == 39' \
  && pass || fail "eval --frames: all frames below 1, frames 1-39 at 1"
expect_bad_input "eval --frames reversed" "" -- "$bin" eval --pred "$work/a" --truth "$work/b" --frames 9-3
expect_bad_input "eval --frames none there" "" -- "$bin" eval --pred "$work/a" --truth "$work/b" --frames 500-600

# --- bad input ---------------------------------------------------------------
mkdir -p "$work/empty" "$work/ro"
printf 'garbage' >"$work/corrupt.png"
cp "$work/a/mask_0000.png" "$work/pp/mask_0001.png"   # 360x300 ...
cp "$work/pt/mask_0000.png" "$work/pt/mask_0001.png"  # ... against 100x80
mkdir -p "$work/a3" && cp "$work/a/mask_000"[0-2].png "$work/a3/"
expect_bad_input "no arguments" "" -- "$bin"
expect_bad_input "unknown command" "" -- "$bin" frobnicate
expect_bad_input "unknown flag" "$work/o1" -- "$bin" synth --motion walk --output "$work/o1" --bogus
# A misspelt flag is named (with the flag meant), before a required one is
# missed; the command is named once.
expect_bad_input "misspelt flag" "" -- "$bin" animate --image x.png --refrence y --output "$work/o1b"
grep -q "^cmotion animate: error: --refrence: unknown flag (did you mean --reference?)" "$work/stderr" \
  && pass || fail "misspelt flag message: $(cat "$work/stderr")"
expect_bad_input "bad choice" "" -- "$bin" animate --image x.png --reference y --output "$work/o1c" --synthesis rigid
[ "$(grep -o 'cmotion animate' "$work/stderr" | wc -l)" -eq 1 ] && pass || fail "prefix twice: $(cat "$work/stderr")"
expect_bad_input "missing --output" "" -- "$bin" synth --motion walk
expect_bad_input "unknown motion" "$work/o2" -- "$bin" synth --motion moonwalk --output "$work/o2"
expect_bad_input "unknown body" "$work/o3" -- "$bin" synth --body giant --output "$work/o3"
expect_bad_input "bad size" "$work/o4" -- "$bin" synth --size 10 --output "$work/o4"
expect_bad_input "zero frames" "$work/o5" -- "$bin" synth --frames 0 --output "$work/o5"
expect_bad_input "output parent missing" "$work/no/such/o6" -- "$bin" synth --frames 2 --output "$work/no/such/o6"
expect_bad_input "bad video extension" "$work/o7.webm" -- "$bin" synth --frames 2 --output "$work/o7.webm"
expect_bad_input "eval missing truth" "$work/ov1" -- "$bin" eval --pred "$work/a" --truth "$work/missing" --overlay "$work/ov1"
expect_bad_input "eval empty folder" "$work/ov2" -- "$bin" eval --pred "$work/empty" --truth "$work/a" --overlay "$work/ov2"
expect_bad_input "eval corrupt mask" "$work/ov3" -- bash -c "mkdir -p '$work/c' && cp '$work/corrupt.png' '$work/c/mask_0000.png' && '$bin' eval --pred '$work/c' --truth '$work/a' --overlay '$work/ov3'"
expect_bad_input "eval size mismatch" "$work/ov4" -- "$bin" eval --pred "$work/pp" --truth "$work/pt" --overlay "$work/ov4"
expect_bad_input "eval missing frame" "$work/ov5" -- "$bin" eval --pred "$work/a3" --truth "$work/a" --overlay "$work/ov5"
# A folder holding files cmotion did not write is never replaced.
mkdir -p "$work/precious" && echo keep >"$work/precious/notes.txt.bak"
expect_bad_input "foreign output folder" "" -- "$bin" synth --frames 2 --output "$work/precious"
[ -f "$work/precious/notes.txt.bak" ] && pass || fail "foreign folder was touched"
# Unwritable output folder (skipped as root, who can write anywhere).
if [ "$(id -u)" -ne 0 ]; then
  chmod 500 "$work/ro"
  expect_bad_input "unwritable output" "$work/ro/o8" -- "$bin" synth --frames 2 --output "$work/ro/o8"
  chmod 700 "$work/ro"
fi
# An output that is the input itself.
expect_bad_input "overlay onto input" "" -- "$bin" eval --pred "$work/a" --truth "$work/b" --overlay "$work/a"

# --- correspond ---------------------------------------------------------------
"$bin" correspond "$work/a/mask_0003.png" "$work/a/mask_0004.png" --output "$work/corr.png" --json --points 120 >"$work/corr.json" \
  && pass || fail "correspond"
# Consecutive frames: every match is near its source point.
json_ok "$work/corr.json" -- 'len(j["pairs"]) == 120 and all(len(p) == 4 for p in j["pairs"])' \
  'all(0 <= i < 120 for i in j["error_matches"])' \
  'max(abs(p[0] - p[2]) + abs(p[1] - p[3]) for p in j["pairs"]) < 80' && pass || fail "correspond JSON"
[ -s "$work/corr.png" ] && pass || fail "correspond picture"
python3 - "$work" <<'PY'
import sys, zlib, struct
raw = b''.join(b'\x00' + bytes(100) for y in range(80))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
open(sys.argv[1] + '/blank.png', 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 100, 80, 8, 0, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
PY
expect_bad_input "correspond empty mask" "$work/c1.png" -- "$bin" correspond "$work/blank.png" "$work/a/mask_0004.png" --output "$work/c1.png"
expect_bad_input "correspond missing file" "$work/c2.png" -- "$bin" correspond "$work/nope.png" "$work/a/mask_0004.png" --output "$work/c2.png"
# With the two frames' colours (frames of one video).
"$bin" correspond "$work/a/mask_0003.png" "$work/a/mask_0004.png" --colours "$work/a/frame_0003.png" "$work/a/frame_0004.png" \
  --output "$work/corr_colours.png" --json >"$work/corr_colours.json" && [ -s "$work/corr_colours.png" ] && pass || fail "correspond --colours"
json_ok "$work/corr_colours.json" -- 'len(j["pairs"]) == 200' && pass || fail "correspond --colours JSON"
# Frames 1 and 6 of the walk: the legs have passed each other, and the JSON
# lists the points matched swapped (none between frames 3 and 4).
"$bin" correspond "$work/a/mask_0001.png" "$work/a/mask_0006.png" --colours "$work/a/frame_0001.png" "$work/a/frame_0006.png" \
  --output "$work/corr_crossed.png" --json >"$work/corr_crossed.json" && pass || fail "correspond crossed legs"
json_ok "$work/corr_crossed.json" "$work/corr_colours.json" -- 'len(j["swapped"]) >= 20' \
  'all(0 <= i < 200 for i in j["swapped"])' 'j2["swapped"] == []' && pass || fail "correspond crossed legs JSON"
expect_bad_input "correspond colours size" "$work/c3.png" -- "$bin" correspond "$work/a/mask_0003.png" "$work/a/mask_0004.png" --colours "$work/blank.png" "$work/a/frame_0004.png" --output "$work/c3.png"
expect_bad_input "correspond onto input" "" -- "$bin" correspond "$work/a/mask_0003.png" "$work/a/mask_0004.png" --output "$work/a/mask_0003.png"

# --- manifold ------------------------------------------------------------------
"$bin" manifold --reference "$work/a" --output "$work/fig5.png" --points 80 --json -q >"$work/fig5.json" \
  && pass || fail "manifold"
json_ok "$work/fig5.json" -- 'j["frames"] == 40 and j["points"] == 80' \
  'len(j["back_projected"]) == 40 and len(j["back_projected"][0]) == 80' \
  '1 <= len(j["embedding"]) <= 6 and len(j["embedding"][0]) == 40 * 80' && pass || fail "manifold JSON"
[ -s "$work/fig5.png" ] && pass || fail "manifold picture"
expect_bad_input "manifold missing reference" "$work/m1.png" -- "$bin" manifold --reference "$work/nope" --output "$work/m1.png"
expect_bad_input "manifold bad feature" "$work/m2.png" -- "$bin" manifold --reference "$work/a" --output "$work/m2.png" --feature xyz
mkdir -p "$work/one" && cp "$work/a/mask_0000.png" "$work/one/"
expect_bad_input "manifold one frame" "$work/m3.png" -- "$bin" manifold --reference "$work/one" --output "$work/m3.png"
expect_bad_input "manifold mixed sizes" "$work/m4.png" -- "$bin" manifold --reference "$work/pp" --output "$work/m4.png"

# --- silhouettes ----------------------------------------------------------------
# The figure walking over its textured scene, as a folder of frames: ViBe
# (the default) recovers its masks at IoU 0.945 (measured), the median of
# the 20 frames at 0.973 (MOG2 takes this slow walker for background).
"$bin" synth --motion walk --body adult --frames 20 --output "$work/sil_in" -q
"$bin" silhouettes --input "$work/sil_in" --output "$work/sil" --track 85,184 -q && pass || fail "silhouettes"
n=$(ls "$work/sil" | grep -c '^mask_'); [ "$n" -eq 20 ] && pass || fail "silhouettes wrote $n masks"
"$bin" eval --pred "$work/sil" --truth "$work/sil_in" --json >"$work/sil_eval.json" && pass || fail "silhouettes eval"
json_ok "$work/sil_eval.json" -- 'j["mean"]["iou"] > 0.93' && pass || fail "silhouettes IoU"
"$bin" silhouettes --input "$work/sil_in" --output "$work/sil_med" --track 85,184 --method median -q \
  && "$bin" eval --pred "$work/sil_med" --truth "$work/sil_in" --json >"$work/sil_med.json" && pass || fail "silhouettes median"
json_ok "$work/sil_med.json" -- 'j["mean"]["iou"] > 0.96' && pass || fail "silhouettes median IoU"
json_ok "$work/sil/run.json" -- 'j["method"] == "vibe" and j["first"] == 0 and j["last"] == 19' \
  'j["stopped_at"] == -1 and j["track"]["clean"]' && pass || fail "silhouettes run.json"
# Every person: the figure's track, at the video's frame numbers.
"$bin" silhouettes --input "$work/sil_in" --output "$work/sil_all" --all --from 2 --overlay "$work/sil_all.mp4" -q \
  && pass || fail "silhouettes --all"
json_ok "$work/sil_all/tracks.json" -- '(best := max(j["tracks"], key=lambda r: r["clean_frames"]))' \
  'best["first"] == 2 and best["last"] == 19 and best["clean"]' \
  'set(best) >= {"id", "first", "last", "frames", "clean", "box"}' && pass || fail "silhouettes --all tracks.json"
[ -f "$work/sil_all/track_000/mask_0002.png" ] && [ -f "$work/sil_all/track_000/crop_0019.png" ] \
  && [ ! -e "$work/sil_all/track_000/mask_0001.png" ] && pass || fail "silhouettes --all numbering"
# --all writes each track's masks and its frames cropped to its boxes (the
# boxes in tracks.json), not whole frames in every track's folder unless
# --full-frames asks for them.
json_ok -v d="$work/sil_all/track_000" "$work/sil_all/tracks.json" -- '(t := j["tracks"][0])["id"] == 0' \
  'not glob.glob(d + "/frame_*")' '(crops := sorted(glob.glob(d + "/crop_*.png")))' \
  'len(crops) == t["frames"] == len(t["boxes"])' \
  'all(png_size(c) == tuple(t["boxes"][int(c[-8:-4]) - t["first"]][2:]) for c in crops)' \
  'all(png_size(c.replace("crop_", "mask_")) == (360, 300) for c in crops)' \
  && pass || fail "silhouettes --all: crops, not whole frames"
"$bin" silhouettes --input "$work/sil_in" --output "$work/sil_full" --all --full-frames --from 2 -q \
  && [ -f "$work/sil_full/track_000/frame_0019.png" ] && [ -f "$work/sil_full/track_000/crop_0019.png" ] \
  && pass || fail "silhouettes --all --full-frames"
[ -s "$work/sil_all.mp4" ] && pass || fail "silhouettes --overlay"
"$bin" silhouettes --input "$work/sil_in" --output "$work/sil_list" --all --list -q && [ -f "$work/sil_list/tracks.json" ] \
  && [ ! -e "$work/sil_list/track_000" ] && pass || fail "silhouettes --list"
# A walker who enters the picture (the walk played backwards, from past the
# right edge): --track-id writes the track's longest clean run, not the
# frames cut by the edge (measured: border at 14-16, clean 17-29): the
# edge cuts the track's first frames.
"$bin" synth --motion walk --body adult --frames 30 --travel 4 --output "$work/enter_fwd" -q
mkdir -p "$work/enter"
for ((i = 0; i < 30; i++)); do
  cp "$(printf '%s/enter_fwd/frame_%04d.png' "$work" "$i")" "$(printf '%s/enter/frame_%04d.png' "$work" $((29 - i)))"
done
"$bin" silhouettes --input "$work/enter" --output "$work/enter_list" --all --list -q \
  && "$bin" silhouettes --input "$work/enter" --output "$work/enter_id" --track-id 0 -q \
  && json_ok -v d="$work/enter_id" "$work/enter_list/tracks.json" "$work/enter_id/run.json" -- \
       '(lc := (t := j["tracks"][0])["longest_clean"])' \
       't["first"] < lc[0]' '(j2["first"], j2["last"]) == tuple(lc)' \
       'len(glob.glob(d + "/mask_*")) == lc[1] - lc[0] + 1' \
  && pass || fail "silhouettes --track-id: the longest clean run"
# A person who stands still (waving) is part of a background learnt from
# the video; with a clean plate of the scene the whole body is found
# (measured: a 68 x 44 box of the arms without, 68 x 226 with; the truth
# is 66 x 225).
"$bin" synth --motion wave --body adult --frames 20 --output "$work/wplain" --background plain -q
mkdir -p "$work/wonly" && cp "$work"/wplain/frame_*.png "$work/wonly/"
python3 - "$work/plate.png" 360 300 "$work/plate_small.png" <<'PY'
import struct, sys, zlib
def png(path, w, h):
    raw = b"".join(b"\x00" + bytes([200, 200, 200]) * w for _ in range(h))
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
png(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
png(sys.argv[4], 100, 100)
PY
"$bin" silhouettes --input "$work/wonly" --output "$work/w_np" --all --list -q \
  && "$bin" silhouettes --input "$work/wonly" --output "$work/w_p" --all --list -q --background "$work/plate.png" \
  && json_ok "$work/w_np/tracks.json" "$work/w_p/tracks.json" -- \
       '(tallest := lambda d: max([t["box"][3] for t in d["tracks"]] or [0]))' \
       'tallest(j) < 100 and tallest(j2) > 200' && pass || fail "silhouettes --background (a clean plate)"
"$bin" animate --image "$work/wplain/frame_0000.png" --mask "$work/wplain/mask_0000.png" --reference "$work/wonly" \
  --reference-background "$work/plate.png" --output "$work/anim_plate" -q \
  && json_ok "$work/anim_plate/run.json" -- 'j["reference_source"]["background"].endswith("plate.png")' \
       'j["reference_source"]["frames"] == [0, 19]' && pass || fail "animate --reference-background"
expect_bad_input "silhouettes plate of another size" "$work/sil11" -- "$bin" silhouettes --input "$work/wonly" --output "$work/sil11" --background "$work/plate_small.png"
expect_bad_input "silhouettes plate with mog2" "$work/sil12" -- "$bin" silhouettes --input "$work/wonly" --output "$work/sil12" --background "$work/plate.png" --method mog2
expect_bad_input "silhouettes --list alone" "$work/sil6" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil6" --list
expect_bad_input "silhouettes --full-frames alone" "$work/sil13" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil13" --full-frames
expect_bad_input "silhouettes --all with --track" "$work/sil7" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil7" --all --track 85,184
expect_bad_input "silhouettes unknown method" "$work/sil8" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil8" --method vibes
expect_bad_input "silhouettes no such track" "$work/sil9" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil9" --track-id 40
printf 'not a video' >"$work/broken.mp4"
expect_bad_input "silhouettes unreadable video" "$work/sil10" -- "$bin" silhouettes --input "$work/broken.mp4" --output "$work/sil10"
expect_bad_input "silhouettes seed off the person" "$work/sil2" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil2" --track 5,5
expect_bad_input "silhouettes seed outside" "$work/sil3" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil3" --track 5000,5
expect_bad_input "silhouettes bad seed" "$work/sil4" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil4" --track here
expect_bad_input "silhouettes bad range" "$work/sil5" -- "$bin" silhouettes --input "$work/sil_in" --output "$work/sil5" --track 85,184 --from 30

# --- animate -------------------------------------------------------------------
"$bin" synth --motion wave --body child --frames 1 --output "$work/photo" -q
"$bin" synth --motion wave --body adult --frames 8 --output "$work/refw" -q --background plain
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim" -q && pass || fail "animate"
n=$(ls "$work/anim" | grep -c '^frame_'); [ "$n" -eq 8 ] && pass || fail "animate wrote $n frames"
json_ok "$work/anim/run.json" -- 'j["frames"] == 8 and j["seconds"]["total"] > 0' \
  'j["parameters"]["synthesis"] == "lever" and j["parameters"]["reference_colours"] == 3' \
  'j["perspective"]["applied"] is False' && pass || fail "animate run.json"
# The holes' fill is on by default and recorded; --no-fill-holes turns it off.
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim_nofill" --no-fill-holes --frames 2 -q \
  && json_ok "$work/anim/run.json" "$work/anim_nofill/run.json" -- \
       'j["parameters"]["fill_holes"] is True and j2["parameters"]["fill_holes"] is False' \
  && pass || fail "animate --no-fill-holes"
# A reference video, and a folder of its frames without masks: the person
# is extracted (ViBe) and tracked first, and run.json says which and how.
# (A walker: a person who stands still, waving, is part of any background
# model learnt from the video itself.)
"$bin" synth --motion walk --body adult --frames 24 --output "$work/refv.avi" -q
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refv.avi" --reference-range 2-21 --output "$work/anim_v" -q && pass || fail "animate video reference"
json_ok "$work/anim_v/run.json" -- '(r := j["reference_source"])["from"] == "extracted"' \
  'r["segmentation"] == "vibe" and r["range"] == [2, 21] and r["frames"] == [2, 21] and r["tracks"] >= 1' \
  && pass || fail "animate video reference run.json"
n=$(ls "$work/anim_v" | grep -c '^frame_'); [ "$n" -eq 20 ] && pass || fail "animate video reference wrote $n frames (want 20)"
"$bin" synth --motion walk --body adult --frames 20 --output "$work/refwalk" -q --background plain
mkdir -p "$work/refonly" && cp "$work"/refwalk/frame_*.png "$work/refonly/"
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refonly" --output "$work/anim_f" -q --segmentation median && pass || fail "animate frames-only reference"
json_ok "$work/anim_f/run.json" -- 'j["reference_source"]["from"] == "extracted"' \
  'j["reference_source"]["segmentation"] == "median"' && pass || fail "animate frames-only run.json"
expect_bad_input "animate unreadable reference video" "$work/anim_b1" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/broken.mp4" --output "$work/anim_b1"
expect_bad_input "animate range outside the video" "$work/anim_b2" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/refv.avi" --reference-range 10-99 --output "$work/anim_b2"
expect_bad_input "animate range reversed" "$work/anim_b3" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/refv.avi" --reference-range 9-3 --output "$work/anim_b3"
expect_bad_input "animate track nowhere" "$work/anim_b4" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/refv.avi" --track 2,2 --output "$work/anim_b4"
expect_bad_input "animate no such track id" "$work/anim_b5" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/refv.avi" --track-id 9 --output "$work/anim_b5"
expect_bad_input "animate range on a mask folder" "$work/anim_b6" -- "$bin" animate --image "$work/photo/frame_0000.png" \
  --mask "$work/photo/mask_0000.png" --reference "$work/refw" --reference-range 0-3 --output "$work/anim_b6"
# A photo without a mask, box or alpha: the person is found (here by the
# full-body cascade) and cut out; --save-mask writes what was used
# (measured IoU 0.93 against the truth).
"$bin" synth --motion wave --body adult --frames 11 --size 540x450 --output "$work/wave540" -q
"$bin" animate --image "$work/wave540/frame_0010.png" --reference "$work/refv.avi" --output "$work/anim_auto" \
  --save-mask "$work/auto_mask.png" -q && pass || fail "animate a photo without a mask"
json_ok "$work/anim_auto/run.json" -- '(p := j["person"])["from"] == "detected"' \
  'p["people_found"] >= 1 and len(p["box"]) == 4' && pass || fail "animate found person"
"$bin" eval --pred "$work/auto_mask.png" --truth "$work/wave540/mask_0010.png" --json >"$work/auto_eval.json" 2>/dev/null \
  || cp "$work/auto_mask.png" "$work/auto_pred.png"
mkdir -p "$work/auto_pred" "$work/auto_truth" && cp "$work/auto_mask.png" "$work/auto_pred/mask_0000.png" \
  && cp "$work/wave540/mask_0010.png" "$work/auto_truth/mask_0000.png"
"$bin" eval --pred "$work/auto_pred" --truth "$work/auto_truth" --json >"$work/auto_eval.json" && pass || fail "eval the found mask"
json_ok "$work/auto_eval.json" -- 'j["mean"]["iou"] > 0.88' && pass || fail "the found mask's IoU"
python3 -c "
import zlib, struct, sys
w, h = 200, 200
raw = b''.join(b'\x00' + bytes([90, 120, 150]) * w for _ in range(h))
png = b'\x89PNG\r\n\x1a\n'
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
png += chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
open(sys.argv[1], 'wb').write(png)" "$work/empty_photo.png"
expect_bad_input "animate nobody in the photo" "$work/anim_e1" -- "$bin" animate --image "$work/empty_photo.png" \
  --reference "$work/refv.avi" --output "$work/anim_e1"
expect_bad_input "animate a box GrabCut cannot cut" "$work/anim_e2" -- "$bin" animate --image "$work/empty_photo.png" \
  --bbox 40,20,80,160 --reference "$work/refv.avi" --output "$work/anim_e2"
expect_bad_input "animate --save-mask not a png" "$work/anim_e3" -- "$bin" animate --image "$work/wave540/frame_0010.png" \
  --reference "$work/refv.avi" --output "$work/anim_e3" --save-mask "$work/m.jpg"
# A reference of masks alone: matched by shape, and run.json says so.
mkdir -p "$work/refmasks" && cp "$work"/refw/mask_*.png "$work/refmasks/"
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refmasks" --output "$work/anim_masks" -q && pass || fail "animate masks alone"
json_ok "$work/anim_masks/run.json" -- 'j["parameters"]["reference_colours"] == 0' \
  && pass || fail "animate masks alone run.json"
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim.gif" -q && [ -s "$work/anim.gif" ] && pass || fail "animate gif"
# --speed resamples the reference in time (measured on the stocky figure's
# walk against `synth --speed`: IoU 0.896 at 0.5, 0.897 at 1, 0.902 at 2).
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim_slow" --speed 0.5 -q && pass || fail "animate --speed"
n=$(ls "$work/anim_slow" | grep -c '^frame_'); [ "$n" -eq 15 ] && pass || fail "animate --speed 0.5 wrote $n frames (want 15)"
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim_long" --frames 11 -q 2>"$work/anim_long.err" && pass || fail "animate --frames"
n=$(ls "$work/anim_long" | grep -c '^frame_'); [ "$n" -eq 11 ] && pass || fail "animate --frames 11 wrote $n frames"
# Less than a cycle of walk: not cyclic, so past its end the last posture
# is held, and stderr and run.json say from which frame.
grep -q "not cyclic.*from frame 8 on" "$work/anim_long.err" && pass || fail "animate --frames: no hold warning"
# ... said before the first frame: the first line on stderr.
head -n 1 "$work/anim_long.err" | grep -q "not cyclic" && pass || fail "animate --frames: the hold warning not first"
# An output estimated above a few GB (frames x size) is refused without
# --force, naming the estimate: nothing written, no temporary left.
"$bin" synth --motion walk --body stocky --frames 1 --size 1280x720 --output "$work/photo720" -q
expect_bad_input "animate output too large" "$work/anim_huge" -- "$bin" animate \
  --image "$work/photo720/frame_0000.png" --mask "$work/photo720/mask_0000.png" --reference "$work/refw" \
  --frames 3000 --background transparent --output "$work/anim_huge" -q
grep -q "about 6.9 GB (3000 frames of 1280 x 720).*--force" "$work/stderr" && pass || fail "animate too large: $(cat "$work/stderr")"
json_ok "$work/anim_long/run.json" -- 'j["cycle"]["held_from"] == 8 and not j["cycle"]["looped"]' \
  && pass || fail "animate --frames run.json cycle"
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/refw" --output "$work/anim_still" --travel 0 -q && pass || fail "animate --travel 0"
json_ok "$work/anim_still/run.json" -- 'j["parameters"]["travel"] == 0' && pass || fail "animate --travel run.json"
# Leaving the picture is warned of, quiet or not, and run.json says where.
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/a" --output "$work/anim_far" --travel 5 -q 2>"$work/warn" && pass || fail "animate --travel 5"
# The self-check flags the frames at the picture's edge (frame 0 is not).
json_ok -v warn_file="$work/warn" "$work/anim_far/run.json" -- \
  '(at := j["leaves_picture_at"]) >= 1' '(warn := read(warn_file))' \
  '"warning: the person leaves the picture at frame %d" % at in warn' \
  '(check := j["self_check"])' '(edge := [f["frame"] for f in check["findings"] if f["what"] == "border"])' \
  'min(edge) >= 1' 'all(c["ours"]["at_border"] for c in (check["frames"][k] for k in edge))' \
  '"warning: self-check: " in warn and "at the edge at %d" % min(edge) in warn' \
  && pass || fail "animate leaving the picture: $(cat "$work/warn")"
# --canvas fit grows the frames so that the same run stays whole in them.
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/a" --output "$work/anim_fit" --travel 5 --canvas fit -q 2>"$work/warn_fit" && pass || fail "animate --canvas fit"
json_ok -v fit="$work/anim_fit" -v far="$work/anim_far" -v warn_file="$work/warn_fit" \
  "$work/anim_fit/run.json" -- 'j["leaves_picture_at"] == -1 and j["canvas"]["mode"] == "fit"' \
  'not [f for f in j["self_check"]["findings"] if f["what"] == "border"]' \
  '(frames := sorted(glob.glob(fit + "/frame_*.png")))' \
  '((size := png_size(frames[-1])), (size0 := png_size(sorted(glob.glob(far + "/frame_*.png"))[-1])))' \
  'size[0] > size0[0] and size[1] >= size0[1] and all(png_size(f) == size for f in frames)' \
  '"leaves the picture" not in read(warn_file)' && pass || fail "animate --canvas fit: $(cat "$work/warn_fit")"
expect_bad_input "animate bad canvas" "$work/an12" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an12" --canvas huge
json_ok "$work/anim_still/run.json" -- 'j["leaves_picture_at"] == -1' \
  'not [f for f in j["self_check"]["findings"] if f["what"] == "border"]' && pass || fail "animate --travel 0 stays in the picture"
expect_bad_input "animate bad travel" "$work/an11" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an11" --travel -1
expect_bad_input "animate bad speed" "$work/an10" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an10" --speed 0
expect_bad_input "animate mask size" "$work/an2" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/pt/mask_0000.png" --reference "$work/refw" --output "$work/an2"
expect_bad_input "animate empty mask" "$work/an3" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/blank.png" --reference "$work/refw" --output "$work/an3"
# A reference frame of another size than its mask: named, exit 2.
mkdir -p "$work/refsize" && cp "$work"/refw/*.png "$work/refsize/"
cp "$work/pt/mask_0000.png" "$work/refsize/frame_0003.png"
expect_bad_input "animate reference frame size" "$work/an8" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refsize" --output "$work/an8"
grep -q 'frame_0003.png' "$work/stderr" && pass || fail "animate reference frame size names the file"
expect_bad_input "animate bad synthesis" "$work/an7" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an7" --synthesis rigid
expect_bad_input "animate bad perspective" "$work/an9" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an9" --perspective always
expect_bad_input "animate bad background" "$work/an4" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an4" --background purple
# --start auto finds the reference frame the photo was posed at (photo =
# another body's kick frame 3; measured eq. 16 distances 0.254 0.236 0.158
# 0.106 0.202 …), plays from it, and says so in run.json.
"$bin" synth --motion kick --body child --frames 4 --output "$work/kickphoto" -q
"$bin" synth --motion kick --body adult --frames 8 --output "$work/kickref" -q --background plain
"$bin" animate --image "$work/kickphoto/frame_0003.png" --mask "$work/kickphoto/mask_0003.png" \
  --reference "$work/kickref" --output "$work/anim_auto" --start auto --mesh-overlay -q && pass || fail "animate --start auto"
n=$(ls "$work/anim_auto" | grep -c '^frame_'); [ "$n" -eq 5 ] && pass || fail "animate --start auto wrote $n frames (want 5)"
json_ok "$work/anim_auto/run.json" -- 'j["parameters"]["start"] == 3 and len(j["start_distances"]) == 7' \
  && pass || fail "animate --start auto run.json"
# The same motion, another body: every part of the outline matched to
# reference outline of the length the heights give (measured 0).
json_ok "$work/anim_auto/run.json" -- 'j["outline_match"]["beyond_lever_limits"] < 0.05' \
  'not j["outline_match"]["mismatch"]' && pass || fail "animate --start auto outline_match"
# A deep squat's photo driven by a wave: no reference frame is near its
# pose, and stderr and run.json say so.
"$bin" synth --motion squat --body child --frames 13 --output "$work/squat13" -q
"$bin" animate --image "$work/squat13/frame_0012.png" --mask "$work/squat13/mask_0012.png" \
  --reference "$work/refw" --output "$work/anim_far" -q 2>"$work/anim_far.err" && pass || fail "animate far pose"
grep -q "pose is far from every reference frame" "$work/anim_far.err" && pass || fail "animate far pose: no warning"
# ... and its outline is not matched to like lengths of the wave's (0.35
# of it measured beyond the lever's limits).
grep -q "of the photo's outline is matched to a stretch of the reference's outline" "$work/anim_far.err" \
  && json_ok "$work/anim_far/run.json" -- 'j["outline_match"]["mismatch"]' \
       'j["outline_match"]["beyond_lever_limits"] > 0.1' && pass || fail "animate far pose: outline mismatch not said"
json_ok "$work/anim_far/run.json" -- 'j["pose_match"]["far"] and j["pose_match"]["nearest_distance"] > 0.5' \
  && pass || fail "animate far pose run.json"
expect_bad_input "animate bad start" "$work/an5" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an5" --start 7
expect_bad_input "animate start not a number" "$work/an6" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/an6" --start soon
expect_bad_input "animate onto reference" "" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/refw"

# --- bench and measure ------------------------------------------------------------
"$bin" bench --filter 'BM_LapjvRandom/200' --repetitions 1 --json >"$work/bench.json" && pass || fail "bench"
json_ok "$work/bench.json" -- 'j["benchmarks"] and j["benchmarks"][0]["name"].startswith("BM_LapjvRandom/200")' \
  && pass || fail "bench JSON"
expect_bad_input "bench unknown filter" "" -- "$bin" bench --filter 'NoSuchBenchmark' --repetitions 1
"$bin" bench --table --repetitions 1 --frames 8 --threads 2 >"$work/table.txt" && python3 - "$work/table.txt" <<'PY' && pass || fail "bench --table: $(cat "$work/table.txt")"
import re, sys
text = open(sys.argv[1]).read()
rows = re.findall(r"^(\d+x\d+) +\d+ \|(.*)$", text, re.M)
assert [r[0] for r in rows] == ["549x554", "552x376", "300x387", "556x818", "500x333"], rows
for size, rest in rows:
    nums = [float(v.rstrip("x")) for v in rest.replace("|", " ").split()]
    assert len(nums) == 14 and all(v > 0 for v in nums), (size, nums)
# animate, then repair: each output at 1 and 2 threads, positive times.
runs = re.findall(r"^(none|folder|mp4) +([12]) +([0-9.]+) +([0-9.]+)", text, re.M)
assert [(o, t) for o, t, _, _ in runs] == [(o, t) for o in ("none", "folder", "mp4") for t in "12"] * 2, runs
assert all(float(s) > 0 and float(f) > 0 for _, _, s, f in runs), runs
assert len(re.findall(r"x one thread$", text, re.M)) == 6, text
assert re.search(r"^per frame, ms of processor time: synthesis [0-9.]+, ARAP solve [0-9.]+, texture [0-9.]+", text, re.M), text
PY
expect_bad_input "bench --table bad threads" "" -- "$bin" bench --table --threads -1
expect_bad_input "bench --plots without --scaling" "$work/plots_none" -- "$bin" bench --table --plots "$work/plots_none"
expect_bad_input "measure unknown" "" -- "$bin" measure everything
# The synthesis study, short: every motion x body; the adult driving itself
# must come back close to its own masks (measured 0.94 at 6 frames, 100
# points; the other bodies 0.89).
"$bin" measure synthesis --frames 6 --points 100 --json >"$work/synthesis.json" && pass || fail "measure synthesis"
json_ok "$work/synthesis.json" -- 'len(j) == 35' \
  'all(0 <= r[k] <= 1 for r in j for k in ("estimated", "worst", "true_partners", "true_paths"))' \
  '(same := [r["estimated"] for r in j if r["body"] == "adult"])' \
  '(other := [r["estimated"] for r in j if r["body"] != "adult"])' \
  'sum(same) / len(same) > 0.9' 'sum(other) / len(other) > 0.8' && pass || fail "measure synthesis JSON"
# Per part: animate draws every part better than the photo held still.
json_ok "$work/synthesis.json" -- \
  '(others := [r["parts"] for r in j if r["body"] != "adult"])' \
  '(wrong := lambda key, part: sum(p[key][part]["uncovered"] + p[key][part]["miscoloured"] for p in others) / sum(p[key][part]["truth"] for p in others))' \
  'all(0 < wrong("animate", part) < wrong("held", part) <= 1 for part in ("legs", "arms", "body"))' \
  && pass || fail "measure synthesis per part"
# The default lever formulation against plain displacement transfer on the
# same short study: better on the other bodies (measured 0.893 vs 0.886),
# the same on the adult driving itself (0.939 both).
"$bin" measure synthesis --frames 6 --points 100 --synthesis displacement --no-parts --json \
  >"$work/synthesis_disp.json" && pass || fail "measure synthesis --synthesis displacement"
json_ok "$work/synthesis.json" "$work/synthesis_disp.json" -- \
  '(mean := lambda rows, same: (e := [r["estimated"] for r in rows if (r["body"] == "adult") == same]) and sum(e) / len(e))' \
  'mean(j, False) > mean(j2, False) + 0.003' 'abs(mean(j, True) - mean(j2, True)) < 0.005' \
  && pass || fail "lever above displacement"

# --- repair --------------------------------------------------------------------
# A walk with frames 10-13 absent and 20-21 blacked out (their masks kept).
"$bin" synth --motion walk --body stocky --frames 30 --output "$work/rclip" -q
"$bin" synth --motion walk --body adult --frames 40 --travel 0.5 --size 720x300 --background plain --output "$work/rref" -q
mkdir -p "$work/rdamaged"
for i in $(seq 0 29); do
  f=$(printf %04d "$i")
  if [ "$i" -ge 10 ] && [ "$i" -le 13 ]; then continue; fi
  cp "$work/rclip/mask_$f.png" "$work/rdamaged/"
  if [ "$i" -eq 20 ] || [ "$i" -eq 21 ]; then cp "$work/blank.png" "$work/rdamaged/frame_$f.png.tmpl"; fi
  cp "$work/rclip/frame_$f.png" "$work/rdamaged/"
done
python3 - "$work/rdamaged" <<'PY2'
import sys, zlib, struct
raw = b''.join(b'\x00' + bytes(3 * 360) for y in range(300))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 360, 300, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
for i in (20, 21): open(sys.argv[1] + '/frame_%04d.png' % i, 'wb').write(png)
PY2
rm -f "$work"/rdamaged/*.tmpl
"$bin" repair --video "$work/rdamaged" --missing auto --reference "$work/rref" --output "$work/rout" -q \
  && pass || fail "repair --missing auto"
n=$(ls "$work/rout" | grep -c '^frame_'); m=$(ls "$work/rout" | grep -c '^mask_')
[ "$n" -eq 30 ] && [ "$m" -eq 30 ] && pass || fail "repair wrote $n frames, $m masks (want 30 each)"
json_ok "$work/rout/run.json" -- '[f["index"] for f in j["missing"]] == [10, 11, 12, 13, 20, 21]' \
  '[f["reason"] for f in j["missing"]] == ["absent"] * 4 + ["blank"] * 2' \
  '[(x["first"], x["last"], x["before"], x["after"]) for x in j["gaps"]] == [(10, 13, 9, 14), (20, 21, 19, 22)]' \
  'all(x["method"] == "paper" and len(x["spans"]) >= 1 for x in j["gaps"])' 'j["masks_from"] == "clip"' \
  && pass || fail "repair run.json"
# The repaired frames against the clip's own (walk, gaps of 4 and 2).
mkdir -p "$work/rtruth" "$work/rpred"
for i in 10 11 12 13 20 21; do f=$(printf %04d "$i"); cp "$work/rclip/mask_$f.png" "$work/rtruth/"; cp "$work/rout/mask_$f.png" "$work/rpred/"; done
"$bin" eval --pred "$work/rpred" --truth "$work/rtruth" --json >"$work/reval.json" && pass || fail "repair eval"
json_ok "$work/reval.json" -- 'j["mean"]["iou"] > 0.85' && pass || fail "repaired frames' IoU: $(head -c 300 "$work/reval.json")"
# The good frames are as they were.
python3 - "$work/rdamaged" "$work/rout" <<'PY2' && pass || fail "repair keeps the good frames"
import sys, zlib, struct
def pixels(path):
    data = open(path, 'rb').read()
    pos, idat, ihdr = 8, b'', None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        if kind == b'IHDR': ihdr = struct.unpack('>IIBBBBB', data[pos + 8:pos + 21])
        if kind == b'IDAT': idat += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    return ihdr, zlib.decompress(idat)
# PNG rows may be filtered differently; compare the decoded rows by undoing
# the filters of both.
def unfilter(ihdr, raw):
    w, h, depth, colour = ihdr[0], ihdr[1], ihdr[2], ihdr[3]
    bpp = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    stride = w * bpp
    out, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(bytes(line)); prev = line
    return colour, b''.join(out)
for i in (0, 9, 14, 29):
    a = unfilter(*pixels(sys.argv[1] + '/frame_%04d.png' % i))
    b = unfilter(*pixels(sys.argv[2] + '/frame_%04d.png' % i))
    assert a == b, i
PY2
# Without a reference: the person's own motion either side of each gap.
"$bin" repair --video "$work/rdamaged" --missing 10-13,20-21 --reference self --output "$work/rout_self" -q \
  && pass || fail "repair --reference self"
json_ok "$work/rout_self/run.json" -- 'all(x["reference_frames"] for x in j["gaps"])' \
  && pass || fail "repair --reference self run.json"
for method in hold linear flow xu2008 ding2007; do
  "$bin" repair --video "$work/rdamaged" --missing 10-13,20-21 --reference "$work/rref" --method "$method" \
    --output "$work/rout_$method.gif" -q && [ -s "$work/rout_$method.gif" ] && pass || fail "repair --method $method"
done
"$bin" repair --video "$work/rdamaged" --missing 10-13 --reference "$work/rref" --method xu2008 --output "$work/rout_xu" -q \
  && json_ok "$work/rout_xu/run.json" -- 'j["gaps"][0]["method"] == "xu2008" and len(j["gaps"][0]["templates"]) == 5' \
  && pass || fail "repair xu2008 run.json"
# A reference video: its person extracted and tracked first.
"$bin" repair --video "$work/rdamaged" --missing 10-13 --reference "$work/refv.avi" --output "$work/rout_vref" -q \
  && json_ok "$work/rout_vref/run.json" -- 'j["reference_source"]["from"] == "extracted"' \
  && pass || fail "repair with a reference video"
# A clip of people without masks: the person to repair named by track id
# (or by a point on them), everyone tracked against the clip's median.
"$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person-id 0 --output "$work/rout_person" -q \
  && json_ok "$work/rout_person/run.json" -- 'j["masks_from"] == "tracked"' \
       'j["person"]["track"] == 0 and j["person"]["people"] >= 1' && pass || fail "repair --person-id"
expect_bad_input "repair --person on nobody" "$work/rp1" -- "$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person 2,2 --output "$work/rp1"
expect_bad_input "repair --person garbage" "$work/rp2" -- "$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person 1,2,3 --output "$work/rp2"
expect_bad_input "repair --person outside the frames" "$work/rp3" -- "$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person 9999,5 --output "$work/rp3"
expect_bad_input "repair --person-frame alone" "$work/rp4" -- "$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person-frame 3 --output "$work/rp4"
expect_bad_input "repair --person with the clip's own masks" "$work/rp5" -- "$bin" repair --video "$work/rdamaged" --missing 10-13 --reference self --person 100,100 --output "$work/rp5"
expect_bad_input "repair --person-id no such track" "$work/rp6" -- "$bin" repair --video "$work/refv.avi" --missing 10-13 --reference self --person-id 7 --output "$work/rp6"
expect_bad_input "repair missing out of range" "$work/ro1" -- "$bin" repair --video "$work/rdamaged" --missing 28-35 --reference "$work/rref" --output "$work/ro1"
expect_bad_input "repair missing reversed" "$work/ro2" -- "$bin" repair --video "$work/rdamaged" --missing 13-10 --reference "$work/rref" --output "$work/ro2"
expect_bad_input "repair missing overlapping" "$work/ro3" -- "$bin" repair --video "$work/rdamaged" --missing 1-5,4-6 --reference "$work/rref" --output "$work/ro3"
expect_bad_input "repair missing garbage" "$work/ro4" -- "$bin" repair --video "$work/rdamaged" --missing soon --reference "$work/rref" --output "$work/ro4"
expect_bad_input "repair missing everything" "$work/ro5" -- "$bin" repair --video "$work/rdamaged" --missing 0-29 --reference "$work/rref" --output "$work/ro5"
mkdir -p "$work/rblack"
for i in 0 1 2; do cp "$work/rdamaged/frame_0020.png" "$work/rblack/frame_000$i.png"; done
expect_bad_input "repair no good frame" "$work/ro6" -- "$bin" repair --video "$work/rblack" --missing auto --reference "$work/rref" --output "$work/ro6"
mkdir -p "$work/rshort" && cp "$work/rref/mask_0000.png" "$work/rref/mask_0001.png" "$work/rshort/"
expect_bad_input "repair reference too short" "$work/ro7" -- "$bin" repair --video "$work/rdamaged" --missing 10-13 --reference "$work/rshort" --output "$work/ro7"
expect_bad_input "repair unknown method" "$work/ro8" -- "$bin" repair --video "$work/rdamaged" --missing 10-13 --reference "$work/rref" --output "$work/ro8" --method magic
expect_bad_input "repair missing clip" "$work/ro9" -- "$bin" repair --video "$work/nope" --missing 1-2 --reference "$work/rref" --output "$work/ro9"

# --- existing outputs -----------------------------------------------------------
# A folder holding the user's own files, named as cmotion names its outputs,
# is refused for every command that writes a folder and left byte-identical;
# --force replaces it; a folder cmotion wrote is replaced; an empty one used.
for ext in png txt json gif mp4 avi; do
  d="$work/mine_$ext"; mkdir -p "$d"
  printf 'my own %s' "$ext" >"$d/holiday.$ext"; printf 'notes' >"$d/notes.txt"
  cp -a "$d" "$d.copy"
  expect_bad_input "synth into a foreign folder ($ext)" "" -- "$bin" synth --frames 2 --output "$d" -q
  expect_bad_input "animate into a foreign folder ($ext)" "" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$d" -q
  expect_bad_input "silhouettes into a foreign folder ($ext)" "" -- "$bin" silhouettes --input "$work/sil_in" --output "$d" --track 85,184 -q
  expect_bad_input "eval overlay into a foreign folder ($ext)" "" -- "$bin" eval --pred "$work/a" --truth "$work/b" --overlay "$d"
  diff -r "$d" "$d.copy" >/dev/null && pass || fail "foreign folder ($ext) was changed"
done
grep -q "mine_avi: holds 'holiday.avi', which cmotion did not write" "$work/stderr" && pass || fail "refusal names the folder and the file: $(cat "$work/stderr")"
"$bin" synth --frames 2 --output "$work/mine_png" --force -q && [ -f "$work/mine_png/frame_0001.png" ] && [ ! -e "$work/mine_png/holiday.png" ] \
  && pass || fail "--force replaces a foreign folder"
"$bin" synth --frames 3 --output "$work/mine_png" -q && [ -f "$work/mine_png/frame_0002.png" ] && pass || fail "a folder cmotion wrote is replaced"
mkdir -p "$work/empty_out"
"$bin" synth --frames 2 --output "$work/empty_out" -q && [ -f "$work/empty_out/frame_0001.png" ] && pass || fail "an empty folder is used"
(cd "$work/mine_txt" && "$bin" synth --frames 2 --output . --force -q) 2>"$work/stderr"
[ $? -eq 2 ] && [ "$(wc -l <"$work/stderr")" -eq 1 ] && grep -q "contains the current folder" "$work/stderr" \
  && pass || fail "--output . refused: $(cat "$work/stderr")"
[ -f "$work/mine_txt/holiday.txt" ] && pass || fail "--output . touched the folder"
expect_bad_input "--force onto an input" "" -- "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" --reference "$work/refw" --output "$work/photo" --force -q
# A single-file output replaces only a file of its own kind, never a folder.
printf 'my notes' >"$work/notes.gif"
expect_bad_input "gif over a foreign file" "" -- "$bin" synth --frames 2 --output "$work/notes.gif" -q
[ "$(cat "$work/notes.gif")" = "my notes" ] && pass || fail "foreign .gif was changed"
mkdir -p "$work/folder.mp4"
expect_bad_input "mp4 over a folder" "" -- "$bin" synth --frames 2 --output "$work/folder.mp4" -q
printf 'my picture' >"$work/notes.png"
expect_bad_input "correspond over a foreign png" "" -- "$bin" correspond "$work/a/mask_0003.png" "$work/a/mask_0004.png" --output "$work/notes.png"
"$bin" synth --frames 2 --output "$work/anim.gif" -q && pass || fail "a gif replaces a gif"
# The GIF gets the PNGs' permissions.
[ "$(stat -c %a "$work/anim.gif")" = "$(stat -c %a "$work/a/frame_0000.png")" ] && pass \
  || fail "gif mode $(stat -c %a "$work/anim.gif") vs png $(stat -c %a "$work/a/frame_0000.png")"

# --- help and version ----------------------------------------------------------
"$bin" --version | grep -q '^cmotion [0-9]' && pass || fail "--version"
"$bin" synth --help | grep -q -- '--motion' && pass || fail "synth --help"
"$bin" eval --help | grep -q -- '--truth' && pass || fail "eval --help"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
