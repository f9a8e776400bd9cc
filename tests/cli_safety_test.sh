#!/usr/bin/env bash
# What cmotion will not do to a user's files, as a new user met it: replace a
# video or photo it did not write (without --force), write over an input (even
# with --force), leave a temporary behind after a kill or a Ctrl-C, accept a
# photo as a mask or a word as a number.
set -u
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_refused NAME FILE PATTERN -- command...: exit 2, one line on stderr
# matching PATTERN, FILE's md5 unchanged.
expect_refused() {
  local name=$1 file=$2 pattern=$3
  shift 4
  local before
  before=$(md5sum <"$file")
  "$@" >/dev/null 2>"$work/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then fail "$name: exit $rc, expected 2 ($(head -c 300 "$work/err"))"; return; fi
  if [ "$(wc -l <"$work/err")" -ne 1 ]; then fail "$name: not one line:"; cat "$work/err"; return; fi
  if ! grep -q -- "$pattern" "$work/err"; then fail "$name: '$(cat "$work/err")' lacks '$pattern'"; return; fi
  if [ "$(md5sum <"$file")" != "$before" ]; then fail "$name: $file was changed"; return; fi
  pass
}
# expect_error NAME PATTERN -- command...: exit 2 and one line matching PATTERN.
expect_error() {
  local name=$1 pattern=$2
  shift 3
  "$@" >/dev/null 2>"$work/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then fail "$name: exit $rc, expected 2 ($(head -c 300 "$work/err"))"; return; fi
  if [ "$(wc -l <"$work/err")" -ne 1 ]; then fail "$name: not one line:"; cat "$work/err"; return; fi
  grep -q -- "$pattern" "$work/err" && pass || fail "$name: '$(cat "$work/err")' lacks '$pattern'"
}
no_temporaries() {
  local left
  left=$(find "$work" -name '.*.tmp-*' | head -5)
  [ -z "$left" ] && pass || fail "$1: temporaries left: $left"
}

size=120x100
"$bin" synth --motion walk --body stocky --frames 1 --size $size --output "$work/photo" -q || fail "synth photo"
"$bin" synth --motion walk --body adult --frames 12 --size $size --background plain --output "$work/ref" -q || fail "synth ref"
photo="$work/photo/frame_0000.png" mask="$work/photo/mask_0000.png"
run_animate() { "$bin" animate --image "$photo" --mask "$mask" --reference "$work/ref" --points 60 -q "$@"; }

# --- a user's own video and photo survive ---------------------------------------
# Videos cmotion wrote, their mark then changed: another program's videos.
for ext in avi mp4 gif; do
  "$bin" synth --frames 4 --size $size --output "$work/made.$ext" -q || fail "synth $ext"
  python3 - "$work/made.$ext" "$work/user.$ext" <<'PY'
import sys
data = open(sys.argv[1], 'rb').read()
assert data.count(b'cmotion') == 1, sys.argv[1]
open(sys.argv[2], 'wb').write(data.replace(b'cmotion', b'someone'))
PY
  expect_refused "animate over the user's .$ext" "$work/user.$ext" "user.$ext: exists and cmotion did not write it.*--force" -- run_animate --output "$work/user.$ext"
  expect_refused "synth over the user's .$ext" "$work/user.$ext" "--force" -- "$bin" synth --frames 2 --size $size --output "$work/user.$ext" -q
  "$bin" synth --frames 2 --size $size --output "$work/made.$ext" -q && pass || fail "synth over its own .$ext"
done
cp "$work/user.avi" "$work/user2.avi"
expect_refused "repair over the user's .avi" "$work/user.avi" "--force" -- "$bin" repair --video "$work/ref" --missing 5-6 --reference self --method hold --output "$work/user.avi" -q
expect_refused "silhouettes --overlay over the user's .avi" "$work/user.avi" "--force" -- "$bin" silhouettes --input "$work/made.avi" --output "$work/sil" --overlay "$work/user.avi" -q
run_animate --output "$work/user2.avi" --force && ! cmp -s "$work/user.avi" "$work/user2.avi" && pass || fail "animate --force replaces the user's .avi"
run_animate --output "$work/user2.avi" && pass || fail "animate over the .avi it wrote with --force"
# The user's photo: a PNG cmotion did not write alone.
cp "$photo" "$work/myphoto.png"
expect_refused "correspond over the user's photo" "$work/myphoto.png" "--force" -- "$bin" correspond "$mask" "$work/ref/mask_0003.png" --output "$work/myphoto.png"
expect_refused "manifold over the user's photo" "$work/myphoto.png" "--force" -- "$bin" manifold --reference "$work/ref" --output "$work/myphoto.png" -q
expect_refused "animate --save-mask over the user's photo" "$work/myphoto.png" "--force" -- run_animate --output "$work/anim" --save-mask "$work/myphoto.png"
[ ! -e "$work/anim" ] && pass || fail "a refused --save-mask still wrote the animation"
"$bin" correspond "$mask" "$work/ref/mask_0003.png" --output "$work/pairs.png" && \
  "$bin" correspond "$mask" "$work/ref/mask_0004.png" --output "$work/pairs.png" && pass || fail "correspond over its own picture"
"$bin" manifold --reference "$work/ref" --output "$work/myphoto.png" --force -q && pass || fail "manifold --force"
# An output that is an input: refused even with --force, under any name.
ln "$photo" "$work/hardlink.png"; ln -s "$photo" "$work/symlink.png"
for out in "$photo" "$work/hardlink.png" "$work/symlink.png"; do
  expect_refused "correspond onto its input ($(basename "$out"))" "$photo" "input" -- "$bin" correspond "$photo" "$work/ref/mask_0003.png" --output "$out" --force
done
expect_refused "animate --save-mask onto the photo" "$photo" "input" -- run_animate --output "$work/anim2" --save-mask "$work/hardlink.png" --force
no_temporaries "refusals"

# --- no temporary survives a kill or a Ctrl-C ---------------------------------------
# A long run (4000 frames: longer than the sleep however fast the machine)
# killed at a random moment (the warnings before its first frame aside): SIGINT and SIGTERM remove its
# temporary and say so in one line (exit 130 / 143); SIGKILL leaves it, and
# the next run beside it removes it.
mkdir -p "$work/killed"
kill_at_random() {  # kill_at_random SIGNAL OUTPUT: the run's exit status
  # (Job control on: a background run of a script otherwise ignores SIGINT.)
  set -m
  "$bin" animate --image "$photo" --mask "$mask" --reference "$work/ref" --points 60 -q \
    --frames 4000 --threads 2 --output "$2" 2>"$work/kill_err" &
  local pid=$!
  set +m
  sleep "$(python3 -c 'import random; print(round(random.uniform(0.3, 2.5), 2))')"
  kill -s "$1" "$pid" 2>/dev/null
  wait "$pid"
}
hits=0
for round in 1 2; do
  for out in folder video.mp4 video.gif; do
    for signal in INT TERM; do
      kill_at_random $signal "$work/killed/$out"
      rc=$?
      expected=$([ $signal = INT ] && echo 130 || echo 143)
      if [ $rc -eq 0 ]; then
        pass  # (done before the signal came)
      elif [ $rc -ne "$expected" ]; then
        fail "SIG$signal to animate --output $out: exit $rc, expected $expected ($(head -c 300 "$work/kill_err"))"
      elif [ "$(grep -vc 'warning:' "$work/kill_err")" -ne 1 ] || ! grep -q "interrupted by SIG$signal" "$work/kill_err"; then
        fail "SIG$signal to animate --output $out: stderr '$(cat "$work/kill_err")'"
      else
        hits=$((hits + 1))
        pass
      fi
      no_temporaries "SIG$signal to animate --output $out (round $round)"
    done
  done
done
[ $hits -ge 6 ] && pass || fail "only $hits of 12 runs were still running when killed"
# SIGKILL: the temporary stays until the next run beside it starts.
for out in folder video.mp4; do
  kill_at_random KILL "$work/killed/$out"
  run_animate --output "$work/killed/next-$out" && pass || fail "the run after a SIGKILL"
  no_temporaries "SIGKILL to animate --output $out, then one more run"
done
# A stale temporary of a dead run is removed; a living run's is not.
sleep 0 & dead=$!; wait $dead
mkdir -p "$work/killed/.out.tmp-$dead-0" "$work/killed/.out.tmp-$$-0"
printf 'half' >"$work/killed/.clip.tmp-$dead-1.mp4"
run_animate --output "$work/killed/out" && pass || fail "a run beside stale temporaries"
[ ! -e "$work/killed/.out.tmp-$dead-0" ] && [ ! -e "$work/killed/.clip.tmp-$dead-1.mp4" ] && pass || fail "a dead run's temporaries stayed"
[ -d "$work/killed/.out.tmp-$$-0" ] && pass || fail "a living run's temporary was removed"
rmdir "$work/killed/.out.tmp-$$-0"

# --- masks that are not masks, words that are not numbers ------------------------------
# A photo given as the mask, a colour frame, an inverted mask (most of it on).
python3 - "$work" <<'PY'
import sys, zlib, struct, random
w, h = 120, 100
def png(path, colour, pixel):
    n = 3 if colour else 1
    raw = b''.join(b'\x00' + b''.join(bytes(pixel(x, y)) for x in range(w)) for y in range(h))
    def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2 if colour else 0, 0, 0, 0)) \
        + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
    open(path, 'wb').write(data)
random.seed(3)
png(sys.argv[1] + '/photo-mask.png', False, lambda x, y: [random.randrange(256)])
png(sys.argv[1] + '/inverted-mask.png', False, lambda x, y: [0 if 50 <= x < 60 and 30 <= y < 70 else 255])
PY
expect_error "a photo as --mask" "photo-mask.png: is not a mask.*black or white.*a mask is white" -- "$bin" animate --image "$photo" --mask "$work/photo-mask.png" --reference "$work/ref" --output "$work/m1" -q
expect_error "a colour frame as --mask" "frame_0000.png: is a colour picture.*a mask is white" -- "$bin" animate --image "$photo" --mask "$photo" --reference "$work/ref" --output "$work/m2" -q
expect_error "an inverted --mask" "inverted-mask.png: is not a mask: 97% of it is foreground" -- "$bin" animate --image "$photo" --mask "$work/inverted-mask.png" --reference "$work/ref" --output "$work/m3" -q
mkdir -p "$work/photo-ref" && cp "$work"/ref/*.png "$work/photo-ref/" && cp "$work/photo-mask.png" "$work/photo-ref/mask_0004.png"
expect_error "a photo among the reference's masks" "mask_0004.png: is not a mask" -- "$bin" animate --image "$photo" --mask "$mask" --reference "$work/photo-ref" --output "$work/m4" -q
expect_error "a photo among repair's reference masks" "mask_0004.png: is not a mask" -- "$bin" repair --video "$work/ref" --missing 5-6 --reference "$work/photo-ref" --output "$work/m5" -q
for m in 1 2 3 4 5; do [ ! -e "$work/m$m" ] && pass || fail "a refused mask left output m$m"; done
# A word given to a number flag.
expect_error "--travel=abc" "--travel: 'abc' is not a number" -- "$bin" animate --image "$photo" --mask "$mask" --reference "$work/ref" --output "$work/n1" --travel=abc -q
expect_error "--frames ten" "--frames: 'ten' is not a number" -- "$bin" animate --image "$photo" --mask "$mask" --reference "$work/ref" --output "$work/n2" --frames ten -q
expect_error "--threads two" "--threads: 'two' is not a number" -- "$bin" repair --video "$work/ref" --missing 5-6 --reference self --output "$work/n3" --threads two -q
expect_error "--fps fast" "--fps: 'fast' is not a number" -- "$bin" synth --output "$work/n4.gif" --fps fast -q
expect_error "--travel 11 is out of range" "--travel: .*range" -- "$bin" animate --image "$photo" --mask "$mask" --reference "$work/ref" --output "$work/n5" --travel 11 -q
no_temporaries "refused masks and numbers"

echo "cli_safety: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
