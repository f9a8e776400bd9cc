#!/usr/bin/env bash
# The crash matrix: every repair method with every reference kind (a folder of
# masks, a video, self) on every clip kind (a folder with absent frames, a
# folder with blacked frames, a video), and animate's reference kinds (a
# folder of masks, a folder of frames alone, a video) into every output kind
# (a folder, .mp4, .avi, .gif). Each run must exit 0 and write every frame;
# a repaired gap must hold the person. Tiny clips: CI runs it under the
# sanitizers too.
set -u
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# (60 contour points: a third of the default's time, the same code paths.)
frames=20 size=120x100 gap=9-11 points=60
"$bin" synth --motion walk --body stocky --frames $frames --size $size --output "$work/clip" -q || fail "synth clip"
"$bin" synth --motion walk --body stocky --frames $frames --size $size --output "$work/clip.avi" -q || fail "synth clip.avi"
"$bin" synth --motion walk --body adult --frames $frames --size $size --background plain --output "$work/ref" -q || fail "synth ref"
"$bin" synth --motion walk --body adult --frames $frames --size $size --output "$work/ref.avi" -q || fail "synth ref.avi"
mkdir -p "$work/ref-frames" && cp "$work"/ref/frame_*.png "$work/ref-frames/"

# Absent: frames and masks 9-11 left out. Blacked: frames 9-11 black, no mask.
mkdir -p "$work/absent" "$work/blacked"
cp "$work"/clip/*.png "$work/absent/" && cp "$work"/clip/*.png "$work/blacked/"
rm "$work"/absent/{frame,mask}_00{09,10,11}.png "$work"/blacked/mask_00{09,10,11}.png
python3 - "$work/blacked" "${size%x*}" "${size#*x}" <<'PY'
import sys, zlib, struct
folder, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
raw = b''.join(b'\x00' + bytes(3 * w) for _ in range(h))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) \
    + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
for i in (9, 10, 11): open('%s/frame_%04d.png' % (folder, i), 'wb').write(data)
PY

# A run: exit 0, `frames` frames in the output folder, and the gap's masks
# overlapping the truth's (the person is there, not a blank).
check_folder() {
  local name=$1 out=$2 gap_frames=$3
  local n
  n=$(ls "$out" 2>/dev/null | grep -c '^frame_')
  if [ "$n" -ne "$frames" ]; then fail "$name: $n frames, expected $frames"; return; fi
  [ -f "$out/run.json" ] || { fail "$name: no run.json"; return; }
  if [ -n "$gap_frames" ]; then
    local iou
    iou=$("$bin" eval --pred "$out" --truth "$work/clip" --frames "$gap_frames" --json |
      python3 -c 'import json,sys; print(json.load(sys.stdin)["mean"]["iou"])')
    python3 -c "import sys; sys.exit(0 if $iou > 0.2 else 1)" ||
      { fail "$name: the gap's IoU with the truth is $iou"; return; }
  fi
  pass
}

for method in paper hold linear flow xu2008 ding2007; do
  for ref in folder video self; do
    case $ref in folder) r="$work/ref" ;; video) r="$work/ref.avi" ;; self) r=self ;; esac
    for clip in absent blacked video; do
      case $clip in absent | blacked) c="$work/$clip" ;; video) c="$work/clip.avi" ;; esac
      name="repair $method, reference $ref, clip $clip"
      out="$work/out-$method-$ref-$clip"
      "$bin" repair --video "$c" --missing $gap --reference "$r" --method $method \
        --points $points --output "$out" --threads 1 -q 2>"$work/err"
      rc=$?
      if [ $rc -ne 0 ]; then fail "$name: exit $rc: $(head -c 300 "$work/err")"; continue; fi
      # (A video clip's frames are its decoded ones: the truth is compared on folders only.)
      if [ "$clip" = video ]; then check_folder "$name" "$out" ""; else check_folder "$name" "$out" $gap; fi
      rm -rf "$out"
    done
  done
done

for ref in masks frames video; do
  case $ref in masks) r="$work/ref" ;; frames) r="$work/ref-frames" ;; video) r="$work/ref.avi" ;; esac
  for kind in folder mp4 avi gif; do
    name="animate, reference $ref, output $kind"
    out="$work/anim-$ref"
    [ "$kind" = folder ] || out="$out.$kind"
    "$bin" animate --image "$work/clip/frame_0000.png" --mask "$work/clip/mask_0000.png" \
      --reference "$r" --points $points --output "$out" --threads 1 -q 2>"$work/err"
    rc=$?
    if [ $rc -ne 0 ]; then fail "$name: exit $rc: $(head -c 300 "$work/err")"; continue; fi
    if [ "$kind" = folder ]; then
      check_folder "$name" "$out" ""
    elif [ -s "$out" ] && "$bin" repair --video "$out" --missing 1-1 --reference self --method hold \
      --points $points --output "$work/decoded" --threads 1 -q 2>/dev/null && \
      [ "$(ls "$work/decoded" | grep -c '^frame_')" -eq "$frames" ]; then
      pass  # (decoded again to count its frames)
    else
      fail "$name: $out does not decode to $frames frames"
    fi
    rm -rf "$out" "$work/decoded"
  done
done

if ls -a "$work" | grep -q '\.tmp-'; then fail "a temporary was left: $(ls -a "$work" | grep '\.tmp-')"; else pass; fi
echo "cli_matrix: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
