#!/usr/bin/env bash
# Prints the path of vtest.avi (real pedestrians, 768x576, 795 frames), the
# sample video the real-footage tests use. Looks beside the checkout in
# ../shared/data first, then in a local cache, then fetches Debian's
# opencv-doc package (which ships it) and unpacks it into the cache.
# Prints nothing and exits 1 when it cannot be had.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
for candidate in "$top/../shared/data/vtest.avi" \
                 /usr/share/doc/opencv-doc/examples/data/vtest.avi \
                 "$top/.cache/data/vtest.avi"; do
  if [ -s "$candidate" ]; then echo "$candidate"; exit 0; fi
done
cache="$top/.cache/data"
mkdir -p "$cache"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && apt-get download opencv-doc >/dev/null 2>&1) || exit 1
deb=$(ls "$tmp"/opencv-doc_*.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || exit 1
dpkg -x "$deb" "$tmp/x" || exit 1
found=$(find "$tmp/x" -name vtest.avi | head -n 1)
[ -n "$found" ] || exit 1
cp "$found" "$cache/vtest.avi.part" && mv "$cache/vtest.avi.part" "$cache/vtest.avi"
echo "$cache/vtest.avi"
