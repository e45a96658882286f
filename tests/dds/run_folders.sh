#!/bin/sh
# Per-run folders, never overwritten (issue 12, item 2; docs/recording.md, "Where runs go"):
#   1. two default dock-launch runs one after the other in one working directory give two folders
#      in runs/, START-dock1, each named on stderr and on the "output" line; the first one's files
#      are byte for byte what they were before the second run (the second plain, the first
#      --composed: both ways of running make their folder the same way)
#   2. an explicit --out of a finished run is refused before anything runs, one line, exit 2, by
#      dock-launch, dock-recorder and dock-sim alike, and its files are unchanged; dock-sim twice
#      into one new folder: the second refused
#   3. an unfinished recording (a stopped recorder's) is refused by dock-launch (exit 2: a launch is
#      always a new run), and by a recorder of another run: another scenario at its configure
#      (exit 2), the same scenario but another plant at its first row (exit 1), as dock-launch
#      names it when it reaps the recorder first; files unchanged
# Usage: run_folders.sh BIN WORK DOMAIN_A DOMAIN_B
set -u
bin=$1 work=$2 da=$3 db=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
case "$work" in /*) ;; *) work="$(pwd)/$work" ;; esac
fail() { echo "FAIL: $*"; for f in "$work"/*.err; do [ -s "$f" ] && { echo "---- $f"; tail -n 15 "$f"; }; done; exit 1; }
scn="--set T=3"
# every file of a folder, with its checksum: the same list before and after means unchanged
snap() { (cd "$1" && find . -type f | sort | xargs sha256sum); }
cd "$work" || exit 1

# ---- 1. two default runs ----
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$da" --no-plot --composed $scn >run1.out 2>run1.err || fail "first default run: exit $?"
first=$(ls runs 2>/dev/null)
[ "$(echo "$first" | grep -c .)" -eq 1 ] || fail "after one run, runs/ holds '$first'"
echo "$first" | grep -Eq '^[0-9]{8}T[0-9]{6}\.[0-9]{3}Z-dock1$' || fail "the folder is named '$first', not START-dock1"
grep -qF "dock-launch: the run's folder: runs/$first" run1.err || fail "dock-launch did not name the run's folder on stderr"
grep -qF "output  runs/$first/trajectory.csv" run1.out || fail "the output line does not name runs/$first: $(cat run1.out)"
grep -q '"run_end":[[:space:]]*"complete"' "runs/$first/recording.json" || fail "the first run is not complete"
snap "runs/$first" >first.before
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$db" --no-plot $scn >run2.out 2>run2.err || fail "second default run: exit $?"
n=$(ls runs | grep -c .)
[ "$n" -eq 2 ] || fail "after two runs, runs/ holds $n folders: $(ls runs)"
second=$(ls runs | grep -vxF "$first")
grep -qF "output  runs/$second/trajectory.csv" run2.out || fail "the second output line does not name runs/$second"
snap "runs/$first" >first.after
cmp first.before first.after || fail "the second run changed the first run's folder"
cmp "runs/$first/trajectory.csv" "runs/$second/trajectory.csv" || fail "the same scenario gave two trajectories"
echo "ok: two default runs, two folders ($first, $second); the first's $(wc -l <first.before) files unchanged"

# ---- 2. an explicit --out of a finished run: refused, exit 2, one line, unchanged ----
refused() { # NAME EXPECTED_STATUS ERRFILE: the exit status, one line naming the refusal, files unchanged
  [ "$rc" -eq "$2" ] || fail "$1 exited $rc, not $2"
  [ "$(wc -l <"$3")" -eq 1 ] || fail "$1 said $(wc -l <"$3") lines, not one: $(cat "$3")"
  grep -q "refused, never overwritten" "$3" || fail "$1 did not say why: $(cat "$3")"
}
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$da" --no-plot --out "runs/$first" $scn >l.out 2>l.err; rc=$?
refused dock-launch 2 l.err
"$bin/dock-recorder" --domain "$da" --out "runs/$first" >r.out 2>r.err; rc=$?
refused dock-recorder 2 r.err
# shellcheck disable=SC2086
"$bin/dock-sim" --out "runs/$first" $scn >s.out 2>s.err; rc=$?
refused dock-sim 2 s.err
snap "runs/$first" >first.after
cmp first.before first.after || fail "a refused --out changed the finished run's files"
# shellcheck disable=SC2086
"$bin/dock-sim" --out sim $scn >/dev/null 2>sim1.err || fail "dock-sim into a new folder"
snap sim >sim.before
# shellcheck disable=SC2086
"$bin/dock-sim" --out sim $scn >/dev/null 2>sim2.err; rc=$?
refused "dock-sim (again)" 2 sim2.err
snap sim >sim.after
cmp sim.before sim.after || fail "the second dock-sim changed the first one's files"
echo "ok: --out of a finished run refused with one line and exit 2 (dock-launch, dock-recorder, dock-sim); files unchanged"

# ---- 3. an unfinished recording: dock-launch refuses it, a recorder of another run too ----
cp -a "runs/$first" stopped || exit 1
python3 - stopped/recording.json <<'EOF' || fail "cannot make the stopped recording"
import json, sys
j = json.load(open(sys.argv[1]))
j["run_end"] = "stopped_by_signal"  # what a recorder stopped mid-run leaves (docs/fault-tolerance.md)
open(sys.argv[1], "w").write(json.dumps(j, indent=1))
EOF
snap stopped >stopped.before
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$da" --no-plot --out stopped $scn >l3.out 2>l3.err; rc=$?
refused "dock-launch (unfinished)" 2 l3.err
# the recorder of a new run given that folder: dock-launch starts it with its own --out, the
# wrapper swaps in the stopped one
cat >rec-into-stopped <<EOF
#!/bin/sh
n=\$#; prev=""
for a in "\$@"; do [ "\$prev" = --out ] && a="$work/stopped"; set -- "\$@" "\$a"; prev=\$a; done
shift \$n
exec "$bin/dock-recorder" "\$@"
EOF
chmod +x rec-into-stopped
# the recorder failed; its exit status as dock-launch names it, when dock-launch reaped it first
# (the plant, which hears the recorder's FAILED health, may end first and be the one named)
recorder_status() { # STATUS ERRFILE
  grep -q "^dock-recorder: FAILED" "$2" || fail "the recorder did not fail: $(grep '^dock-launch:' "$2")"
  st=$(sed -n 's/^dock-launch: dock-recorder exited with status \([0-9]*\);.*/\1/p' "$2")
  [ -z "$st" ] || [ "$st" -eq "$1" ] || fail "the recorder exited $st, not $1"
}
# another scenario: refused at the recorder's configure, exit 2
"$bin/dock-launch" --domain "$da" --no-plot --out other1 --set T=2.5 --replace "dock-recorder=$work/rec-into-stopped" \
  >l4.out 2>l4.err && fail "a run whose recorder was given another scenario's recording succeeded"
grep -q "dock-recorder: .*--out $work/stopped holds the unfinished recording of another scenario.*refused, never overwritten" l4.err ||
  fail "the recorder did not refuse another scenario's recording"
recorder_status 2 l4.err
# the same scenario, another plant (a new run): refused at the first row, exit 1
# shellcheck disable=SC2086
"$bin/dock-launch" --domain "$da" --no-plot --out other2 $scn --replace "dock-recorder=$work/rec-into-stopped" \
  >l5.out 2>l5.err && fail "a run whose recorder was given another run's recording succeeded"
grep -q "dock-recorder: $work/stopped holds the unfinished recording of another run .*refused, never overwritten" l5.err ||
  fail "the recorder did not refuse another run's recording"
recorder_status 1 l5.err
snap stopped >stopped.after
cmp stopped.before stopped.after || fail "a refused recorder changed the unfinished recording's files"
echo "ok: an unfinished recording refused by dock-launch (exit 2) and by the recorders of other runs (another scenario: exit 2, another plant: exit 1); files unchanged"
