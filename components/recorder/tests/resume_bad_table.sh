#!/bin/sh
# A restarted dock-recorder whose --out holds an unfinished recording (trajectory.csv.tmp and a
# recording.run naming a run) with a recording.h5.tmp whose one table has rank 2: refused at
# configure, before the run, with one line naming the file, the table and its rank, exit 2; the
# files left as they are. On the code before the type map's check it went on to the run (and at
# its first row read the table's two-number extent into one integer).
# dock-gnc alone publishes ScenarioParams and ApproachPlan (TRANSIENT_LOCAL), which the recorder's
# configure waits for. Real Cyclone DDS, built-in loopback-only config (CYCLONEDDS_URI empty).
# Usage: resume_bad_table.sh BIN_DIR WORK DOMAIN
set -u
bin=$1 work=$2 domain=$3
here=$(dirname "$0")
rm -rf "$work" && mkdir -p "$work/out" || exit 1
out=$work/out
printf 't,x1,v1,x2,v2,x3,v3,x4,v4,y3,vy3,F_ix,F_iy,F_c,mode,cmd_step,F_thr,F_c_applied\n' >"$out/trajectory.csv.tmp"
/usr/bin/python3 "$here/bad_table.py" "$out/recording.h5.tmp" PlantTruth rank2 || { echo "FAIL: h5py"; exit 1; }
timeout 60 "$bin/dock-gnc" --domain "$domain" --startup-timeout 40 >"$work/gnc.out" 2>"$work/gnc.err" &
gnc=$!
# recording.run names a run of this very scenario (a plant writer of a killed run), so that the
# scenario check passes and the table alone decides
for _ in $(seq 100); do
  hash=$(sed -n 's/^dock-gnc: scenario \([0-9a-f]*\) published.*/\1/p' "$work/gnc.err")
  [ -n "$hash" ] && break
  sleep 0.1
done
[ -n "$hash" ] || { echo "FAIL: dock-gnc published no scenario"; kill "$gnc"; cat "$work/gnc.err"; exit 1; }
printf '00112233445566778899aabbccddeeff %s\n' "$hash" >"$out/recording.run"
before=$(cd "$out" && md5sum recording.h5.tmp trajectory.csv.tmp recording.run)
timeout 30 "$bin/dock-recorder" --domain "$domain" --out "$out" >"$work/rec.out" 2>"$work/rec.err"
rc=$?
kill "$gnc" 2>/dev/null
wait "$gnc" 2>/dev/null
errs=$(grep -c "rank 2" "$work/rec.err")
echo "dock-recorder exit $rc; lines naming the rank: $errs"
grep "rank 2" "$work/rec.err"
after=$(cd "$out" && md5sum recording.h5.tmp trajectory.csv.tmp recording.run)
[ "$rc" -eq 2 ] || { echo "FAIL: exit $rc, expected 2"; tail -n 20 "$work/rec.err"; exit 1; }
grep -Eq "dock-recorder.*$out/recording.h5.tmp: the table PlantTruth has rank 2, not 1" "$work/rec.err" && [ "$errs" -eq 1 ] ||
  { echo "FAIL: not one line naming the file, the table and its rank"; cat "$work/rec.err"; exit 1; }
[ "$before" = "$after" ] || { echo "FAIL: the files changed"; exit 1; }
[ ! -e "$out/recording.h5.damaged" ] || { echo "FAIL: the file was put aside as damaged"; exit 1; }
echo "PASS"
