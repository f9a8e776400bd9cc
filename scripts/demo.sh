#!/usr/bin/env bash
# The demo: cmotion's main job on a built-in default. A stocky figure's photo
# is animated with a walk performed by another body (the adult figure), and
# the result written as frames and as a GIF.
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
echo
echo "demo: photo $work/photo/frame_0000.png, reference motion $work/reference-walk/"
echo "demo: animated frames (RGBA), masks and run.json in $out/animated/"
echo "demo: animation in $out/animated.gif"
