#!/usr/bin/env bash
# The demo: cmotion's two jobs on a built-in default. A stocky figure's photo
# is animated with a walk performed by another body (the adult figure), and
# the result written as frames and as a GIF; then a clip of the stocky
# figure walking, with two gaps (frames 8-11 absent, 20-23 damaged), is
# repaired with the adult's walk as the reference.
set -euo pipefail
bin=$1
out=$2
mkdir -p "$out"
work="$out/inputs"
mkdir -p "$work"
"$bin" synth --motion walk --body adult --frames 30 --travel 0.5 --background plain \
  --output "$work/reference-walk" --quiet
"$bin" synth --motion walk --body stocky --frames 1 --output "$work/photo" --quiet
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/reference-walk" --output "$out/animated" --quiet
"$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
  --reference "$work/reference-walk" --output "$out/animated.gif" --quiet
# The clip with two gaps: frames 8-11 left out, 20-23 damaged.
"$bin" synth --motion walk --body stocky --frames 32 --output "$work/clip" --quiet
rm -rf "$work/damaged-clip" && mkdir -p "$work/damaged-clip"
for f in "$work"/clip/frame_*.png; do
  name=$(basename "$f"); i=$((10#${name:6:4}))
  [ "$i" -ge 8 ] && [ "$i" -le 11 ] && continue
  cp "$f" "$work/clip/mask_${name:6:4}.png" "$work/damaged-clip/"
done
# Frames 20-23 damaged: frame 0 spliced over them (a glitch of the transfer).
for i in 20 21 22 23; do cp "$work/clip/frame_0000.png" "$work/damaged-clip/frame_00$i.png"; done
"$bin" repair --video "$work/damaged-clip" --missing 8-11,20-23 --reference "$work/reference-walk" \
  --output "$out/repaired" --quiet
"$bin" repair --video "$work/damaged-clip" --missing 8-11,20-23 --reference "$work/reference-walk" \
  --output "$out/repaired.gif" --quiet
echo
echo "demo: photo $work/photo/frame_0000.png, reference motion $work/reference-walk/"
echo "demo: animated frames (RGBA), masks and run.json in $out/animated/"
echo "demo: animation in $out/animated.gif"
echo "demo: clip with frames 8-11 missing and 20-23 damaged: $work/damaged-clip/"
echo "demo: repaired frames (every index), masks and run.json in $out/repaired/"
echo "demo: repaired clip in $out/repaired.gif"
