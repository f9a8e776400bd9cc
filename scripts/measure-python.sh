#!/usr/bin/env bash
# measure-python.sh [BUILD]: the Python module's two figures of
# docs/performance.md, one run at a time:
#  1. cmotion.animate_frames' peak memory (/usr/bin/time -v, maximum resident
#     set) over 200 and 2 000 frames of the same case (flat: within 1.2x);
#  2. the module's animate against `cmotion animate` on 2 threads, the same
#     case (200 frames to a folder; the photo is the stocky figure's, the
#     reference the adult's 60-frame walk at travel 0.5): wall seconds of the
#     CLI, of the module's animate alone (frames left in memory) and of the
#     module's animate followed by cmotion.write, best of three.
# Run from the repository's top folder after `make python`.
set -euo pipefail
build=$(realpath "${1:-build}")
bin=$build/src/cmotion/cmotion
py=$(sed -n 's/^Python_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
export PYTHONPATH=$build/python
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$bin" synth --motion walk --body stocky --frames 1 --output "$work/photo" -q
"$bin" synth --motion walk --body adult --frames 60 --travel 0.5 --background plain --output "$work/ref" -q

echo "animate_frames: peak resident memory"
for n in 200 2000; do
  /usr/bin/time -v "$py" -c "
import cmotion, sys
n = 0
for frame, mask in cmotion.animate_frames('$work/photo/frame_0000.png', '$work/photo/mask_0000.png',
                                          reference='$work/ref', frames=$n, threads=2):
    n += 1
assert n == $n
" 2>"$work/time.txt"
  kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
  secs=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")
  echo "  $n frames: $kb KiB, $secs"
done

echo "animate on 2 threads, 200 frames to a folder: wall seconds"
best() { sort -n | head -1; }
for k in 1 2 3; do
  rm -rf "$work/cli"
  s=$(date +%s.%N)
  "$bin" animate --image "$work/photo/frame_0000.png" --mask "$work/photo/mask_0000.png" \
    --reference "$work/ref" --frames 200 --threads 2 --output "$work/cli" -q 2>/dev/null
  echo "cli $(echo "$(date +%s.%N) - $s" | bc)"
  rm -rf "$work/py"
  "$py" -c "
import time; t = time.monotonic()
import cmotion
r = cmotion.animate('$work/photo/frame_0000.png', '$work/photo/mask_0000.png', reference='$work/ref',
                    frames=200, threads=2)
a = time.monotonic()
cmotion.write('$work/py', r, threads=2)
print('module', time.monotonic() - t)
print('module_alone', a - t)
"
done >"$work/times.txt"
for what in cli module module_alone; do
  echo "  $what: $(awk -v w="$what" '$1 == w { print $2 }' "$work/times.txt" | best) s" \
       "(runs: $(awk -v w="$what" '$1 == w { printf "%.2f ", $2 }' "$work/times.txt"))"
done
cmp -s <(cd "$work/cli" && cat frame_*.png mask_*.png | md5sum) \
       <(cd "$work/py" && cat frame_*.png mask_*.png | md5sum) \
  && echo "  the two folders' frames and masks are the same files" \
  || echo "  the two folders differ"
