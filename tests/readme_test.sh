#!/usr/bin/env bash
# Runs the README's tour and tutorial as they are written (the blocks
# between <!-- tour --> / <!-- tutorial --> and their closing markers), in a
# scratch copy of the layout they expect: build/src/cmotion/cmotion is the
# binary under test. The tutorial's own files (my_video.mp4, my_photo.png,
# my_clip.mp4) are made with `synth` first. Checks that every command exits
# 0, that the scores the tour prints are what it promises, and that the
# outputs exist. Usage: readme_test.sh BIN README
set -uo pipefail
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
readme=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build/src/cmotion"
ln -s "$bin" "$work/build/src/cmotion/cmotion"
failed=0
fail() { echo "FAIL: $*"; failed=1; }
block() {  # block NAME: the sh lines between <!-- NAME --> and <!-- /NAME -->
  awk -v open="<!-- $1 -->" -v shut="<!-- /$1 -->" '
    $0 == open { on = 1; next } $0 == shut { on = 0 } on && !/^```/' "$readme"
}
for name in tour tutorial; do
  [ -n "$(block "$name")" ] || fail "the README has no $name block"
done

# The tour, top to bottom, with -e: any command that fails stops it.
block tour >"$work/tour.sh"
(cd "$work" && bash -e tour.sh) >"$work/tour.out" 2>"$work/tour.err" || {
  fail "the tour stopped: $(tail -3 "$work/tour.err")"
}
# Its two evals print a mean line each: the animation's, then the repair's.
mapfile -t means < <(awk '$1 == "mean" { print $2 }' "$work/tour.out")
[ "${#means[@]}" -eq 2 ] || fail "the tour printed ${#means[@]} mean lines, expected 2"
python3 - "${means[@]}" <<'PY' || fail "the tour's scores: ${means[*]}"
import sys
animate, repair = map(float, sys.argv[1:3])
# The README says "about 0.9" for the animation (measured 0.893); the repair
# of a 6-frame gap measured 0.942.
assert animate > 0.85, animate
assert repair > 0.85, repair
PY
for f in tour/walk/frame_0023.png tour/walk/run.json tour/walk.gif tour/correspondence.png \
  tour/manifold.png tour/repaired/frame_0012.png tour/repaired/run.json; do
  [ -s "$work/$f" ] || fail "the tour did not write $f"
done

# The tutorial, with the user's files made up first.
mkdir -p "$work/tut"
(
  cd "$work/tut" &&
    "$bin" synth --motion walk --body adult --frames 60 --travel 0.5 --output my_video.mp4 -q &&
    "$bin" synth --motion walk --body stocky --frames 1 --size 400x500 --output photo -q &&
    cp photo/frame_0000.png my_photo.png &&
    "$bin" synth --motion walk --body stocky --frames 48 --output my_clip.mp4 -q
) || fail "making the tutorial's files"
{ echo 'export PATH="'"$work"'/build/src/cmotion:$PATH"'; block tutorial; } >"$work/tutorial.sh"
(cd "$work/tut" && bash -e ../tutorial.sh) >"$work/tut.out" 2>"$work/tut.err" || {
  fail "the tutorial stopped: $(tail -3 "$work/tut.err")"
}
for f in people/tracks.json out.mp4 my_mask.png on-the-spot.gif repaired.mp4 repaired/frame_0025.png \
  clip-people/tracks.json repaired-person.mp4; do
  [ -s "$work/tut/$f" ] || fail "the tutorial did not write $f"
done
[ "$failed" -eq 0 ] && echo "README tour and tutorial: pass"
exit "$failed"
