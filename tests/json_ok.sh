#!/usr/bin/env bash
# Sourced by the CLI tests: one way to read and check the JSON cmotion writes.
# json_ok [-v NAME=VALUE]... FILE... -- EXPR...: whether each Python
# expression EXPR holds, in order, of the JSON documents FILE ("-": stdin),
# bound to j, j2, j3, ...; NAME is bound to the string VALUE, and json, os,
# glob, re, read(path) (a file's text) and png_size(path) ((width, height))
# are at hand; `name := value` in one expression is seen by the next. On
# the first that does not hold, says which on stderr and returns 1.
json_ok_py='
import glob, json, os, re, struct, sys
args = sys.argv[1:]
nv = int(args[0]); names, args = args[1:1 + nv], args[1 + nv:]
nf = int(args[0]); files, exprs = args[1:1 + nf], args[1 + nf:]
def read(path):
    with open(path) as f:
        return f.read()
def png_size(path):
    with open(path, "rb") as f:
        return struct.unpack(">II", f.read(24)[16:24])
env = {"json": json, "os": os, "glob": glob, "re": re, "read": read, "png_size": png_size}
for nv in names:
    k, _, v = nv.partition("=")
    env[k] = v
for k, f in enumerate(files):
    env["j" if k == 0 else "j%d" % (k + 1)] = json.load(sys.stdin) if f == "-" else json.loads(read(f))
for e in exprs:
    try:
        ok = eval(e, env)
    except Exception as x:
        ok, e = False, "%s (%s: %s)" % (e, type(x).__name__, x)
    if not ok:
        print("json_ok: not true of %s: %s" % (" ".join(files), e), file=sys.stderr)
        sys.exit(1)
'
json_ok() {
  local names=() files=()
  while [ "$1" = -v ]; do names+=("$2"); shift 2; done
  while [ "$1" != -- ]; do files+=("$1"); shift; done
  shift
  python3 -c "$json_ok_py" "${#names[@]}" "${names[@]}" "${#files[@]}" "${files[@]}" "$@"
}
