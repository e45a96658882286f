#!/bin/sh
# The project's mutation harness (issue 23, item 7): put each realistic one-line bug listed in
# tests/mutants/*.mutant (format: tests/mutants/README.md) into a scratch copy of HEAD, build it,
# run the tests the mutant names and report it killed (a named test failed, or the build failed)
# or survived (every named test passed). Exits 1 if any mutant survived or could not be judged.
#
# Usage: scripts/mutate.sh [NAME]...      (default: every tests/mutants/*.mutant; NAME without .mutant)
#
# The scratch copy is a git worktree of HEAD in $MUTATE_DIR/tree with its own build directory
# $MUTATE_DIR/build, both made once and reused: each mutant then rebuilds incrementally, and the
# mutated file is restored from git after it (and before it, should a killed run have left it).
# The named tests run inside a private network namespace (unshare --net, lo up), so a mutant's DDS
# traffic never leaves the machine nor meets another run.
#
# Environment:
#   MUTATE_DIR      scratch folder (default build-mutate, ignored by git)
#   MUTATE_TIMEOUT  ctest --timeout per test [s] (default 600)
#   MUTATE_BUDGET   wall time allowed for one mutant's tests [s] (default 1800)
#   MUTATE_JOBS     ctest -j (default 1: the machine is shared)
#   MUTATE_BUILD_TIMEOUT  wall time allowed for one mutant's build [s] (default 900); a build that
#                   hangs is not judged (ERROR), never counted as killed
set -eu
cd "$(dirname "$0")/.."
repo=$PWD
dir=${MUTATE_DIR:-$repo/build-mutate}
case $dir in /*) ;; *) dir=$repo/$dir ;; esac
tree=$dir/tree
bld=$dir/build
per_test=${MUTATE_TIMEOUT:-600}
budget=${MUTATE_BUDGET:-1800}
jobs=${MUTATE_JOBS:-1}
build_budget=${MUTATE_BUILD_TIMEOUT:-900}
for v in "$per_test" "$budget" "$jobs" "$build_budget"; do
  case $v in ''|*[!0-9]*) echo "mutate.sh: MUTATE_TIMEOUT, MUTATE_BUDGET, MUTATE_JOBS and MUTATE_BUILD_TIMEOUT must be whole numbers, got '$v'" >&2; exit 2 ;; esac
done
command -v unshare >/dev/null || { echo "mutate.sh: unshare (util-linux) is needed to run the tests off the network" >&2; exit 2; }

# The mutants to run: every listed one, or those named.
list=$dir/list
mkdir -p "$dir"
: >"$list"
if [ $# -eq 0 ]; then
  for f in tests/mutants/*.mutant; do echo "$f" >>"$list"; done
else
  for n in "$@"; do
    f=tests/mutants/${n%.mutant}.mutant
    [ -f "$f" ] || { echo "mutate.sh: no mutant $f" >&2; exit 2; }
    echo "$f" >>"$list"
  done
fi

# The scratch worktree of HEAD: made once; on reuse moved to today's HEAD and cleaned.
head=$(git rev-parse HEAD)
if [ -d "$tree" ] && git -C "$tree" rev-parse --git-dir >/dev/null 2>&1; then
  git -C "$tree" checkout -q --detach -f "$head"
  git -C "$tree" reset -q --hard "$head"
else
  rm -rf "$tree"
  git worktree prune
  git worktree add -q --detach "$tree" "$head"
fi
# The console's browser test needs the web packages; the checkout's own, if it has them.
if [ -e components/console/node_modules ] && [ ! -e "$tree/components/console/node_modules" ]; then
  ln -s "$(readlink -f components/console/node_modules)" "$tree/components/console/node_modules"
fi
if [ ! -f "$bld/CMakeCache.txt" ]; then
  cmake -S "$tree" -B "$bld" >"$dir/configure.log" 2>&1 || { echo "mutate.sh: configuring $bld failed (see $dir/configure.log)" >&2; exit 1; }
fi
echo "mutate.sh: HEAD $(git rev-parse --short "$head"), building the unmutated tree once" >&2
cmake --build "$bld" -j2 >"$dir/build.log" 2>&1 || { echo "mutate.sh: HEAD itself does not build (see $dir/build.log)" >&2; exit 1; }

# field FILE KEY: the value of "KEY: value" (the first such line).
field() { sed -n "s/^$2:[[:space:]]*//p" "$1" | head -n 1; }

# apply FILE ORIGINAL REPLACEMENT: replace the one line of FILE equal to ORIGINAL (both stripped of
# leading and trailing blanks) by REPLACEMENT, keeping the line's indent. Refuses (exit 3) unless
# ORIGINAL occurs exactly once.
apply() {
  python3 - "$1" "$2" "$3" <<'EOF'
import sys
path, orig, repl = sys.argv[1], sys.argv[2].strip(), sys.argv[3].strip()
with open(path, encoding="utf-8") as f:
    lines = f.read().split("\n")
hits = [i for i, l in enumerate(lines) if l.strip() == orig]
if len(hits) != 1:
    print(f"the original line occurs {len(hits)} times in {path}, not once", file=sys.stderr)
    sys.exit(3)
i = hits[0]
indent = lines[i][: len(lines[i]) - len(lines[i].lstrip())]
lines[i] = indent + repl
with open(path, "w", encoding="utf-8") as f:
    f.write("\n".join(lines))
EOF
}

table=$dir/table
: >"$table"
bad=0
row() { printf '%-44s %-9s %5ss  %s\n' "$1" "$2" "$3" "$4" | tee -a "$table" >&2; }
while read -r m; do
  name=$(basename "$m" .mutant)
  file=$(field "$m" file)
  orig=$(field "$m" original)
  repl=$(field "$m" replacement)
  tests=$(field "$m" tests)
  t0=$(date +%s)
  if [ -z "$file" ] || [ -z "$orig" ] || [ -z "$tests" ] || ! grep -q '^replacement:' "$m"; then
    row "$name" ERROR 0 "the mutant lacks file, original, replacement or tests"; bad=1; continue
  fi
  [ -f "$tree/$file" ] || { row "$name" ERROR 0 "no file $file at HEAD"; bad=1; continue; }
  git -C "$tree" checkout -q -- "$file"
  if ! why=$(apply "$tree/$file" "$orig" "$repl" 2>&1); then
    row "$name" REFUSED 0 "$why"; bad=1; continue
  fi
  log=$dir/$name.log
  # bounded: a mutant that makes a program serve on --help hangs help2man in the build (seen)
  set +e
  timeout -k 10 "$build_budget" cmake --build "$bld" -j2 </dev/null >"$log" 2>&1
  brc=$?
  set -e
  if [ "$brc" -eq 124 ] || [ "$brc" -eq 137 ]; then
    pkill -f "$bld/bin/" 2>/dev/null || true # what the build was running, left behind
    git -C "$tree" checkout -q -- "$file"
    row "$name" ERROR $(( $(date +%s) - t0 )) "the build hung past ${build_budget} s: not judged (mend the mutant)"; bad=1; continue
  elif [ "$brc" -ne 0 ]; then
    err=$(grep -m 1 -E 'error|Error' "$log" | cut -c 1-120)
    git -C "$tree" checkout -q -- "$file"
    row "$name" killed $(( $(date +%s) - t0 )) "by the build: $err"; continue
  fi
  n=$(ctest --test-dir "$bld" -N -R "$tests" </dev/null | sed -n 's/^Total Tests: //p')
  if [ "${n:-0}" -eq 0 ]; then
    git -C "$tree" checkout -q -- "$file"
    row "$name" ERROR $(( $(date +%s) - t0 )) "no test matches $tests"; bad=1; continue
  fi
  rm -f "$bld/Testing/Temporary/LastTestsFailed.log"
  set +e
  timeout -k 30 "$budget" unshare --net sh -c 'ip link set lo up && exec ctest --test-dir "$1" -R "$2" -j "$3" --timeout "$4" --output-on-failure' \
    sh "$bld" "$tests" "$jobs" "$per_test" </dev/null >>"$log" 2>&1
  rc=$?
  set -e
  git -C "$tree" checkout -q -- "$file"
  secs=$(( $(date +%s) - t0 ))
  failed=$(sed 's/^[0-9]*://' "$bld/Testing/Temporary/LastTestsFailed.log" 2>/dev/null | tr '\n' ' ')
  skipped=$(grep -c 'Not Run\|\*\*\*Skipped' "$log" || true)
  if [ -n "$failed" ]; then
    row "$name" killed "$secs" "by $failed"
  elif [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    row "$name" killed "$secs" "by its tests overrunning ${budget} s"
  elif [ "$rc" -ne 0 ]; then
    row "$name" ERROR "$secs" "ctest exited $rc with no failed test (see $log)"; bad=1
  elif [ "$skipped" -ne 0 ]; then
    row "$name" SURVIVED "$secs" "$n test(s) passed, $skipped skipped (see $log)"; bad=1
  else
    row "$name" SURVIVED "$secs" "$n test(s) passed: $tests"; bad=1
  fi
done <"$list"

echo
echo "mutant                                       result     time  detail"
cat "$table"
k=$(grep -c ' killed ' "$table" || true)
echo "$k of $(wc -l <"$list" | tr -d ' ') mutants killed (HEAD $(git rev-parse --short "$head"))"
exit $bad
