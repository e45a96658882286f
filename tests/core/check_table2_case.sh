#!/bin/sh
# One case of the paper's Table 2 as dock-sim runs its scenario file: the verdict, and the
# post-impact velocity U+ (U_rel_post_first) against both eq. 21 as the planner computes it
# (dock-design: U x U_post_ratio) and the value the paper prints (the file's "The paper prints:
# U+ = X m/s" comment), each within TOL m/s (docs/testing.md).
# Usage: check_table2_case.sh SIM DESIGN SCENARIO_FILE VERDICT [TOL]
# Exits 0 if all hold, 1 saying which does not.
set -u
sim=$1 design=$2 file=$3 want=$4 tol=${5:-1e-5}
fail() { echo "FAIL: $*"; exit 1; }
out=$("$sim" --scenario "$file") || fail "dock-sim --scenario $file failed"
printf '%s\n' "$out"
verdict=$(printf '%s\n' "$out" | sed -n 's/^verdict  *\([A-Z_]*\).*/\1/p')
u_post=$(printf '%s\n' "$out" | sed -n 's/^U_rel_post_first  *\([-+0-9.eE]*\) m\/s.*/\1/p')
json=$("$design" --scenario "$file" --json) || fail "dock-design --scenario $file failed"
u=$(printf '%s\n' "$json" | sed -n 's/^[[:space:]]*"U_planned":[[:space:]]*\([-+0-9.eE]*\),*$/\1/p')
ratio=$(printf '%s\n' "$json" | sed -n 's/^[[:space:]]*"U_post_ratio":[[:space:]]*\([-+0-9.eE]*\),*$/\1/p')
paper=$(sed -n 's/^;.*The paper prints: U+ = \([-+0-9.eE]*\) m\/s.*/\1/p' "$file")
for v in verdict u_post u ratio paper; do
  eval "x=\$$v"
  [ -n "$x" ] || fail "could not read $v (dock-sim, dock-design or the file's comment changed?)"
done
[ "$verdict" = "$want" ] || fail "verdict $verdict, expected $want"
awk -v s="$u_post" -v u="$u" -v r="$ratio" -v p="$paper" -v tol="$tol" 'BEGIN {
  eq21 = u * r
  printf "U+ simulated %.9g, eq. 21 %.9g (diff %.3g), paper %s (diff %.3g), tolerance %g m/s\n", s, eq21, s - eq21, p, s - p, tol
  d1 = s - eq21; if (d1 < 0) d1 = -d1
  d2 = s - p; if (d2 < 0) d2 = -d2
  if (d1 > tol) { print "FAIL: U+ differs from eq. 21 by more than the tolerance"; exit 1 }
  if (d2 > tol) { print "FAIL: U+ differs from the paper printed value by more than the tolerance"; exit 1 }
}' || exit 1
echo "ok: $verdict, U+ as eq. 21 and the paper"
