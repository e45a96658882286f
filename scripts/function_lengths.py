#!/usr/bin/env python3
"""No C function of the tree is longer than 80 lines (docs/decisions.md: small functions).

Usage: function_lengths.py [SOURCE_DIR] [--limit N]
Prints every function over the limit (lines from its signature to its closing brace) and exits 1
if there is one, 0 otherwise. A function is what starts with a '{' at column 0 below a signature
line and ends at the next '}' at column 0 (the project's formatting; a crude but stable measure).
"""
import os
import re
import sys

EXCLUDED = ()
SKIPPED = ("build", "node_modules", ".git")


def functions(path):
    lines = open(path, errors="replace").read().split("\n")
    start = None
    for i, l in enumerate(lines):
        if start is None:
            if l.startswith("{") and i > 0:
                j = i - 1
                while j > 0 and not re.match(r"^[A-Za-z_].*\(", lines[j]):
                    j -= 1
                m = re.search(r"([A-Za-z_][A-Za-z0-9_]*)\s*\(", lines[j])
                if m and not re.match(r"^(static\s+)?(const\s+)?(struct|typedef|enum|union)\b.*[^)]\s*$", lines[j]) \
                        and "=" not in lines[j].split("(")[0]:
                    start, name, sig = i, m.group(1), j
        elif l.startswith("}"):
            yield i - sig + 1, name, sig + 1
            start = None


def main(argv):
    root, limit = ".", 80
    args = list(argv)
    if "--limit" in args:
        k = args.index("--limit")
        limit = int(args[k + 1])
        del args[k:k + 2]
    if args:
        root = args[0]
    res = []
    for d, dirs, files in os.walk(root):
        rel = os.path.relpath(d, root)
        top = rel.split(os.sep)[0]
        # another checkout inside the tree (scripts/mutate.sh's worktree: its .git is a file) is not this tree
        other_checkout = rel != "." and ".git" in files
        if top in EXCLUDED or any(p in SKIPPED for p in rel.split(os.sep)) or "CMakeCache.txt" in files or other_checkout:
            dirs[:] = []
            continue
        for f in files:
            if f.endswith(".c"):
                p = os.path.join(d, f)
                res += [(n, os.path.relpath(p, root), name, ln) for n, name, ln in functions(p)]
    over = sorted((r for r in res if r[0] > limit), reverse=True)
    for n, p, name, ln in over:
        print(f"{p}:{ln}: {name} is {n} lines (limit {limit})")
    print(f"{len(over)} of {len(res)} functions over {limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
