#!/usr/bin/env bash
# function-lengths.sh [--over N] [DIR...]: the functions of the sources longer
# than N lines (80 unless told), longest first, as "LINES NAME FILE:LINE".
#
# Run from anywhere: scripts/function-lengths.sh          (src/, tests left out)
#                    scripts/function-lengths.sh --over 60 src/cmotion/match
# Exit status 1 when any function is listed, 0 when none is.
#
# Lengths are counted by brace matching, with comments, strings and character
# literals blanked first: a '{' at namespace or class depth after ')' (with
# const, noexcept, override, a trailing return type or a constructor's
# initializer list between) opens a function; lambdas count toward the function
# around them. *_test.cc files are left out. A function whose comment, on the
# lines just above it, holds "Kept whole:" (a published algorithm in its usual
# form, such as Lapjv in match/assignment.cc) is not listed; the reason is
# printed on standard error instead, so every exception stays in sight.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
over=80
if [ "${1:-}" = --over ]; then over=$2; shift 2; fi
[ $# -gt 0 ] || set -- "$here/src"
exec python3 - "$over" "$@" <<'PY'
import os
import re
import sys

NOT_FUNCTIONS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype",
                 "alignof", "noexcept", "requires"}


def blanked(text):
    """The text with comments, strings and char literals replaced by spaces (lines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif text.startswith('R"', i) and re.match(r'R"[^()\s]*\(', text[i:]):
            delim = re.match(r'R"([^()\s]*)\(', text[i:]).group(1)
            j = text.find(")" + delim + '"', i)
            j = n if j < 0 else j + len(delim) + 2
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            quote, j = text[i], i + 1
            while j < n and text[j] != quote and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(n, j + 1)
        else:
            out.append(text[i])
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", text[i:j]))
        i = j
    return "".join(out)


TAIL = re.compile(r"\)\s*(?:const|noexcept|override|final|mutable|&|&&|\s|->\s*[\w:<>,\s*&]+)*$")
INIT_LIST = re.compile(r"\)\s*:\s*[\w:]+\s*[({][^;]*$")


def function_name(head):
    """The name before the parameter list that ends `head`, or None if not a function."""
    m = TAIL.search(head) or INIT_LIST.search(head)
    if not m:
        return None
    pre = head[:m.start() + 1]
    depth, k = 0, len(pre) - 1
    while k >= 0:
        depth += {")": 1, "(": -1}.get(pre[k], 0)
        if depth == 0:
            break
        k -= 1
    before = pre[:max(0, k)]
    if re.search(r"[=,(\[]\s*\[[^\]]*\]\s*(?:<[^>]*>)?\s*$", before) or re.search(r"\]\s*$", before):
        return None  # a lambda
    name = re.search(r"([~\w:]+(?:<[^<>]*>)?)\s*$", before)
    name = name.group(1) if name else "?"
    return None if name.split("::")[-1] in NOT_FUNCTIONS else name


def kept_whole(raw_lines, start):
    """The 'Kept whole:' note in the comment just above line `start` (1-based), or None."""
    k = start - 2
    while k >= 0 and raw_lines[k].strip().startswith("//"):
        if "Kept whole:" in raw_lines[k]:
            return raw_lines[k].strip().lstrip("/ ").strip()
        k -= 1
    return None


def functions(path):
    """(lines, name, first line) of each function body in the file."""
    raw = open(path, errors="replace").read()
    text = blanked(raw)
    starts = [0] + [m.end() for m in re.finditer("\n", text)]
    line_of = lambda pos: __import__("bisect").bisect_right(starts, pos)
    found, stack = [], []  # stack entries: (name or None, first line)
    for pos, c in enumerate(text):
        if c == "{":
            name = None
            if not any(entry[0] for entry in stack):
                name = function_name(text[max(0, pos - 400):pos].rstrip())
            stack.append((name, line_of(pos)))
        elif c == "}" and stack:
            name, first = stack.pop()
            if name:
                found.append((line_of(pos) - first + 1, name, first))
    return found, raw.split("\n")


def main():
    over, roots = int(sys.argv[1]), sys.argv[2:]
    rows, kept = [], []
    for root in roots:
        paths = [root] if os.path.isfile(root) else [
            os.path.join(d, f) for d, _, files in os.walk(root) for f in files]
        for path in sorted(paths):
            if not path.endswith((".cc", ".h")) or path.endswith("_test.cc"):
                continue
            found, raw_lines = functions(path)
            for length, name, first in found:
                if length <= over:
                    continue
                where = f"{os.path.relpath(path)}:{first}"
                note = kept_whole(raw_lines, first)
                (kept if note else rows).append((length, name, where, note))
    for length, name, where, note in sorted(kept, reverse=True):
        print(f"({length} {name} {where}: {note})", file=sys.stderr)
    for length, name, where, _ in sorted(rows, key=lambda r: (-r[0], r[2])):
        print(length, name, where)
    sys.exit(1 if rows else 0)


main()
PY
