#!/usr/bin/env python3
"""No program parses its flags by hand: every one declares them in dock_opt tables
(common/dock_opt.h, docs/framework.md "Options"), so that the parser, --help, the man page and the
error lines cannot disagree. A hand-written loop shows itself by comparing an argument with an
option's spelling: strcmp(argv[i], "--out"), strcmp(f, "--domain"), f == "--time" (C++).

Usage: check_option_loops.py [SOURCE_DIR]
Prints each such comparison (file:line) and exits 1 if there is one, 0 otherwise.
"""
import os
import re
import sys

# A C string literal that is an option's spelling ("-h", "--out"), compared by strcmp/strncmp or ==.
COMPARE = re.compile(r'\b(?:strcmp|strncmp|strcasecmp)\s*\([^;]*"--?[A-Za-z][^"]*"|==\s*"--?[A-Za-z]|"--?[A-Za-z][^"]*"\s*==')
# Where argv is not the program's to parse, or the program must build with no project library.
EXEMPT = {
    # libFuzzer owns argv (its own -flag=value options): the harness only looks for its seed option
    "fuzz/fuzz_scenario.c": "libFuzzer's argv",
    "fuzz/fuzz_sample.c": "libFuzzer's argv",
    # the upstream reproducer and its forger build alone with `cc` (tests/security/pmd_reproducer/README.md)
    "tests/security/pmd_reproducer/pmd_repro.c": "builds without the project",
    "tests/security/dock_forge_pmd.c": "builds without the project",
}
SKIPPED = ("build", "node_modules", ".git")


def main(argv):
    root = argv[0] if argv else "."
    found = []
    for d, dirs, files in os.walk(root):
        rel = os.path.relpath(d, root)
        # a build folder, or another checkout inside the tree (a git worktree such as
        # scripts/mutate.sh's build-mutate/tree: its .git is a file): not this tree's source
        other_checkout = rel != "." and ".git" in files
        if any(p in SKIPPED for p in rel.split(os.sep)) or "CMakeCache.txt" in files or other_checkout:
            dirs[:] = []
            continue
        for f in sorted(files):
            if not f.endswith((".c", ".cc", ".cpp", ".h", ".hpp")):
                continue
            p = os.path.normpath(os.path.join(rel, f))
            if p in EXEMPT:
                continue
            for n, line in enumerate(open(os.path.join(d, f), errors="replace"), 1):
                if COMPARE.search(line):
                    found.append("%s:%d: a hand-written option comparison (declare it in a dock_opt table): %s"
                                 % (p, n, line.strip()))
    for x in found:
        print(x)
    print("%d hand-written option comparisons" % len(found))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
