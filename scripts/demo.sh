#!/usr/bin/env bash
# The demo: runs cmotion's main job on a built-in default and says where the
# output is.
set -euo pipefail
bin=$1
out=$2
mkdir -p "$out"
"$bin" synth --motion walk --body adult --frames 40 --output "$out/walk-adult" --quiet
"$bin" synth --motion wave --body child --frames 24 --output "$out/wave-child.gif" --quiet
echo
echo "demo: frames, masks and meta.json in $out/walk-adult"
echo "demo: animation in $out/wave-child.gif"
