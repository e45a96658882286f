#!/bin/sh
# Run the libFuzzer targets for a bounded time each (issue 5, item 5).
#
# Usage: run_fuzz.sh one TARGET SECONDS WORK
#          run one target from its seed (TARGET --write-seed) for SECONDS; fails on any crash,
#          sanitizer report, leak or time-out (the reproducer is kept in WORK)
#        run_fuzz.sh build SRC_DIR BUILD_DIR SECONDS WORK
#          configure BUILD_DIR as a clang fuzz build of SRC_DIR (whole project instrumented),
#          build the targets and run each one as above; fails (exit 1, one line) when clang or
#          its libFuzzer runtime is missing: CI installs them, a missing tool is no pass
# Environment: DOCK_FUZZ_SECONDS overrides SECONDS (e.g. 300 for a longer campaign).
set -u
fail() { echo "FAIL: $*"; exit 1; }

run_one() { # TARGET SECONDS WORK
  t=$1 secs=${DOCK_FUZZ_SECONDS:-$2} work=$3
  name=$(basename "$t")
  mkdir -p "$work/corpus" "$work/artifacts" || exit 1
  "$t" --write-seed "$work/corpus/seed" || fail "$name --write-seed failed"
  # -timeout: one input that takes longer than 10 s is a hang; -rss_limit_mb: a leak that grows
  "$t" "$work/corpus" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" >"$work/fuzz.log" 2>&1
  rc=$?
  stats=$(grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units)" "$work/fuzz.log" | tr '\n' ' ')
  if [ $rc -ne 0 ]; then
    grep -E "ERROR|SUMMARY|fuzz_(sample|scenario):|runtime error" "$work/fuzz.log" | head -20
    echo "reproducer(s): $(ls "$work/artifacts" 2>/dev/null | tr '\n' ' ')"
    fail "$name exited $rc after fuzzing (log: $work/fuzz.log)"
  fi
  echo "ok: $name ran ${secs} s without a crash: $stats"
}

case "${1:-}" in
  one)
    [ $# -eq 4 ] || { echo "usage: run_fuzz.sh one TARGET SECONDS WORK"; exit 2; }
    rm -rf "$4"
    run_one "$2" "$3" "$4"
    ;;
  build)
    [ $# -eq 5 ] || { echo "usage: run_fuzz.sh build SRC_DIR BUILD_DIR SECONDS WORK"; exit 2; }
    src=$2 bdir=$3 secs=$4 work=$5
    cc=$(command -v clang || command -v clang-14) || { echo "FAIL: clang is not installed (scripts/packages/security.txt)"; exit 1; }
    rt=$("$cc" -print-file-name=libclang_rt.fuzzer-x86_64.a 2>/dev/null)
    [ -f "$rt" ] || rt=$(ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null | head -n 1)
    [ -n "$rt" ] && [ -f "$rt" ] || { echo "FAIL: libFuzzer runtime missing (libclang-rt-14-dev, scripts/packages/security.txt)"; exit 1; }
    here=$(cd "$(dirname "$0")" && pwd)
    CC=$cc cmake -S "$src" -B "$bdir" -DDOCK_FUZZ=ON -DDOCK_SANITIZE=OFF -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_COMPILER_LAUNCHER="$here/no_werror.sh" \
      -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all" >"$bdir.configure.log" 2>&1 ||
      { tail -20 "$bdir.configure.log"; fail "cannot configure the fuzz build in $bdir"; }
    cmake --build "$bdir" -j2 --target dock-fuzz-all >"$bdir.build.log" 2>&1 ||
      { grep -E "error" "$bdir.build.log" | head -20; fail "cannot build the fuzz targets"; }
    rm -rf "$work"
    n=0
    for t in "$bdir"/fuzz/dock-fuzz-*; do
      [ -x "$t" ] || continue
      run_one "$t" "$secs" "$work/$(basename "$t")"
      n=$((n + 1))
    done
    [ $n -ge 11 ] || fail "only $n fuzz targets built"
    echo "ok: $n fuzz targets, ${DOCK_FUZZ_SECONDS:-$secs} s each, no crash"
    ;;
  *) echo "usage: run_fuzz.sh one|build ..."; exit 2 ;;
esac
exit 0
