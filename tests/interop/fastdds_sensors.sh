#!/bin/sh
# Fast DDS (a second vendor) reads the Cyclone plant's sensor topics during case F and gets the
# recorder's numbers: every ProbeSensor (extension = x2 - x1, extension_rate = v2 - v1, F_ix),
# LatchSensor (y3) and RelNavSensor (gap = x3 - x2) sample equals, bit for bit, the row of the
# same step in dock-recorder's trajectory.csv. As documented: LatchSensor (KEEP_ALL) loses no
# sample even for this reader the plant does not wait for; ProbeSensor and RelNavSensor
# (KEEP_LAST 1) may skip samples for a slow reader but always deliver the newest, the last step.
# (The recorder starts 3 s late, so the start gate holds step 0 until Fast DDS has matched.)
# Usage: fastdds_sensors.sh BIN TBIN WORK DOMAIN PROFILE   (runs itself in a network namespace)
set -u
bin=$1 tbin=$2 work=$3 domain=$4 profile=$5
here=$(dirname "$0")
[ -n "${IOP_MISSING:-}" ] && { echo "FAIL: $IOP_MISSING"; exit 1; }
. "$here/netns.sh"
in_netns "$0" "$@"
rm -rf "$work" && mkdir -p "$work" || exit 1
export FASTRTPS_DEFAULT_PROFILES_FILE=$profile
"$tbin/dock-fastdds-sensors" --domain "$domain" --out "$work/fastdds.csv" --timeout 60 2>"$work/fastdds.err" &
peer=$!
# then the recorder's delay leaves the peer time to match
wait_peer_subscribed "$work/fastdds.err" $peer
"$bin/dock-launch" --domain "$domain" --no-plot --delay-recorder 3 --out "$work/run" >"$work/launch.out" 2>"$work/launch.err"
rc=$?
[ $rc -eq 0 ] || kill $peer 2>/dev/null
wait $peer; prc=$?
cat "$work/fastdds.err"; cat "$work/launch.out"
[ $rc -eq 0 ] || { echo "FAIL: dock-launch exited $rc"; cat "$work/launch.err"; exit 1; }
[ $prc -eq 0 ] || { echo "FAIL: the Fast DDS peer exited $prc"; exit 1; }
python3 - "$work/run/trajectory.csv" "$work/fastdds.csv" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
f = lambda r, k: float(r[k])
got = {"ProbeSensor": set(), "LatchSensor": set(), "RelNavSensor": set()}
bad = 0
for line in open(sys.argv[2]):
    v = line.strip().split(",")
    topic, k = v[0], int(v[1])
    if k >= len(rows): continue
    r = rows[k]
    vals = [float(x) for x in v[2:]]
    if topic == "ProbeSensor":
        want = [f(r, "t"), f(r, "x2") - f(r, "x1"), f(r, "v2") - f(r, "v1"), f(r, "F_ix")]
        have = vals[:4]
    elif topic == "LatchSensor":
        want, have = [f(r, "t"), f(r, "y3")], vals[:2]
    else:
        want, have = [f(r, "t"), f(r, "x3") - f(r, "x2")], vals[:2]
    if want != have:
        bad += 1
        if bad <= 5: print("FAIL: %s step %d: Fast DDS got %r, the recorder has %r" % (topic, k, have, want))
    got[topic].add(k)
last = len(rows) - 1
for t, ks in got.items():
    # the plant publishes sensors for steps 0..last (LatchSensor may add one at the model limit)
    missing = [k for k in range(last + 1) if k not in ks]
    print("%s: %d samples from Fast DDS, %d skipped" % (t, len(ks), len(missing)))
    if t == "LatchSensor" and missing:
        print("FAIL: KEEP_ALL LatchSensor lost steps, first %r" % missing[:5]); bad += 1
    if last not in ks or 0 not in ks or len(ks) < (last + 1) // 2:
        print("FAIL: %s: the first and last steps and most samples must arrive" % t); bad += 1
sys.exit(1 if bad else 0)
PY
echo "ok: every sensor sample Fast DDS got equals the recorder's row; KEEP_ALL LatchSensor complete"
