#!/bin/sh
# Every C and C++ file of the tree is as clang-format (the project's .clang-format) writes it.
# Usage: scripts/check_format.sh [SRC] [--fix]   (--fix rewrites the files in place)
# Exit 0: all formatted; 1: some file is not (each named, with the first lines clang-format would
# change); 77: clang-format is missing (a skip; under .ci/run, DOCK_NO_SKIP, a failure).
set -u
src=${1:-$(dirname "$0")/..}
cd "$src" || exit 2
. tests/skip.sh
command -v clang-format >/dev/null || dock_skip "clang-format is not installed (Debian: clang-format)"
[ -r .clang-format ] || { echo "FAIL: no .clang-format in $PWD"; exit 1; }
# the tracked files in a checkout; every source file in a tree without git (a source tarball)
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files=$(git ls-files '*.c' '*.h' '*.cpp')
else
  files=$(find . -path ./build -prune -o -path './build-*' -prune -o -path '*/node_modules' -prune -o \
          \( -name '*.c' -o -name '*.h' -o -name '*.cpp' \) -print)
fi
if [ "${2:-}" = --fix ]; then
  # shellcheck disable=SC2086
  clang-format -i $files
  exit 0
fi
bad=0
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (scripts/check_format.sh --fix, or clang-format -i $f)"
    clang-format "$f" | diff "$f" - | head -n 6
    bad=$((bad + 1))
  fi
done
[ $bad -eq 0 ] || { echo "FAIL: $bad file(s) not as .clang-format writes them"; exit 1; }
echo "ok: $(echo "$files" | wc -w) files as .clang-format writes them"
