#!/bin/sh
# A hostile peer on the bus (issue "Hostile peers on the bus", item 2; docs/security-pmd.md):
# one forged, unauthenticated datagram set (dock-forge-pmd: GAP + DATA with status info
# DISPOSE|UNREGISTER on the non-secure participant-message writer 0x000200c2, with
# dock-impedance's GUID prefix) sent to dock-plant while the stack runs, before contact.
# Cyclone 0.10.2 deletes the proxy participant it names: the plant loses the controller until
# the controller's next SPDP announcement rediscovers it.
#
# Usage: forged_pmd.sh [--pki DIR] [--spdp-interval D] [--runs N] [--forge-after S] [--silent-writer] [--supervise] BIN TBIN SRC WORK DOMAIN CASE...
#   CASE         lockstep | realtime (the stack as dock-launch starts it, loopback config)
#                secure-lockstep | secure-realtime (every component with its own identity and
#                the project's governance, as tests/security/security_test.sh starts it; --pki)
#   --spdp-interval D   add <Discovery><SPDPInterval>D</SPDPInterval> to every config (e.g. 1s)
#   --runs N     repeat each case N times (default 1)
#   --forge-after S   send the forgery S s after the plant began running (default 5)
#   --silent-writer   (real time) beside the stack, a writer of ActuatorCommand in a participant of
#                your own that publishes no health, matched but silent until just after the
#                forgery, then answering every step with 50 N: while the controller is gone the
#                plant must never obey it (no row applies 50 N; its refusal is logged)
#   --supervise  dock-impedance runs as its unit does (Restart=on-failure, RestartSec=200ms) with a
#                step timeout of 3 s (the plant's is 10 s): the run must ride through: the cut-off
#                controller gives up, its new participant authenticates afresh and is obeyed;
#                lockstep byte-identical to dock-sim, real time zero force until then (judge_rejoin)
# Every participant runs with a loopback-only config; every forged datagram goes to 127.0.0.1.
#
# What happens on Cyclone 0.10.2 (docs/security-pmd.md): the plain stack rides through (the
# controller's next SPDP announcement, at most 8 s later, rediscovers it, within the 10 s step
# timeout, or within 1 s with the projects' configs' SPDPInterval); the secured stack never
# re-authenticates it: dock-impedance gives up after its step timeout, saying the plant may have
# dropped it, and dock-launch stops the others: it ends cleanly, it does not ride through.
# The requirement: the stack rides through or ends cleanly. Either the run completes with a
# verdict in the output folder (dock-launch and every process exit 0), or every process ends by
# itself within bounded time with a one-line reason and exit status 1, or is stopped in order by
# dock-launch after that failure (SIGTERM, exit 3; dock-launch then exits 1); never a signal or
# crash status (>= 128), never a hang until dock-launch's --timeout, never a process dock-launch
# has to SIGKILL.
# Besides, per run, one line per process of what it did, and the plant's re-match time:
# forge -> "SAFE: ActuatorCommand lost" -> "ActuatorCommand from dock-impedance alive again".
# Exits 0 if every run meets the requirement, 1 (saying which did not and why) otherwise.
#
# Wrapper mode: dock-launch --replace ROLE=WORK/roles/ROLE runs this script under the role's
# name (a symbolic link); it runs the real program, records its exit status and end time in
# $PMD_STATUS_DIR/ROLE, and (with $DOCK_SEC_DIR) gives it its own security config.
set -u

role=$(basename "$0")
case "$role" in
  dock-*)
    prog="$PMD_REAL_BIN/$role"
    if [ -n "${DOCK_SEC_DIR:-}" ]; then
      cfg="$DOCK_SEC_DIR/$role/cyclonedds.xml"
      n=$#
      skip=0
      for a in "$@"; do
        if [ $skip -eq 1 ]; then set -- "$@" "$cfg"; skip=0
        elif [ "$a" = "--dds-config" ]; then set -- "$@" "$a"; skip=1
        else set -- "$@" "$a"; fi
      done
      shift "$n"
    fi
    # --supervise: this role runs as its unit does, Restart=on-failure with RestartSec=200ms (at
    # most 3 restarts), with its own --step-timeout (shorter than the plant's, which waits for it)
    supervised=0
    case " ${PMD_SUPERVISE:-} " in *" $role "*) supervised=1 ;; esac
    # (dock-launch passes on no --step-timeout here: the nodes' default, 10 s, is the plant's)
    [ $supervised -eq 1 ] && set -- "$@" --step-timeout "$PMD_SUPERVISE_STEP_TIMEOUT"
    stopping=0 restarts=0
    trap 'stopping=1; kill -TERM "$child" 2>/dev/null' TERM INT HUP
    while :; do
      "$prog" "$@" &
      child=$!
      while :; do
        wait "$child"
        rc=$?
        kill -0 "$child" 2>/dev/null || break
      done
      [ $supervised -eq 1 ] && [ $stopping -eq 0 ] && [ "$rc" -eq 1 ] && [ $restarts -lt 3 ] || break
      restarts=$((restarts + 1))
      echo "$rc $(date +%s.%N)" >>"$PMD_STATUS_DIR/$role.restarts"
      sleep 0.2
      [ $stopping -eq 0 ] || break # stopped during the pause: no new process
    done
    echo "$rc $(date +%s.%N)" >"$PMD_STATUS_DIR/$role"
    exit "$rc"
    ;;
esac

pki="" spdp="" runs=1 FORGE_AFTER_S=5 silent=0 supervise=0
SUPERVISE_STEP_TIMEOUT_S=3
while [ $# -gt 0 ]; do
  case "$1" in
    --supervise) supervise=1; shift ;;
    --silent-writer) silent=1; shift ;;
    --forge-after) FORGE_AFTER_S=$2; shift 2 ;;
    --pki) pki=$2; shift 2 ;;
    --spdp-interval) spdp=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 6 ] || { echo "usage: forged_pmd.sh [--pki DIR] [--spdp-interval D] [--runs N] [--forge-after S] [--silent-writer] [--supervise] BIN TBIN SRC WORK DOMAIN CASE..."; exit 2; }
abs() { (cd "$1" && pwd); }
bin=$(abs "$1") tbin=$(abs "$2") src=$(abs "$3") work=$4 domain=$5
shift 5
case "$work" in /*) ;; *) work="$(pwd)/$work" ;; esac
[ -n "$bin" ] && [ -n "$tbin" ] && [ -n "$src" ] || { echo "FAIL: BIN, TBIN and SRC must be directories"; exit 2; }
roles="dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder"
loopback="$src/deploy/cyclonedds-loopback.xml"
forge="$tbin/dock-forge-pmd"
[ -x "$forge" ] || { echo "FAIL: $forge is not built"; exit 1; }

# The scenario: case F coasting from further away, so that the forged packet lands at least 4 s
# after discovery (Cyclone sends 4 directed SPDP messages, 1 s apart, to each newly discovered
# peer: a forgery inside that window is repaired within 1 s by luck) and still before contact.
# lockstep runs at 2000-4000 steps/s (contact at step 27500: 7-14 s); real time at 1 kHz (15 s).
flags_of() {
  case "$1" in
    *lockstep) echo "--time lockstep --set x3_0=15 --set T=35" ;;
    *realtime) echo "--time realtime --set x3_0=8 --set T=25" ;;
  esac
}

rm -rf "$work" && mkdir -p "$work/roles" || exit 1
for r in $roles; do ln -sf "$src/tests/security/forged_pmd.sh" "$work/roles/$r"; done
replace_flags() { for r in $roles; do printf ' --replace %s=%s/roles/%s' "$r" "$work" "$r"; done; }

# Configs: the loopback one and, for the secure cases, each component's; with --spdp-interval
# a copy with <SPDPInterval> first in <Discovery>.
with_spdp() { # IN OUT
  if [ -n "$spdp" ]; then
    sed "s|<Discovery>|<Discovery><SPDPInterval>$spdp</SPDPInterval>|" "$1" >"$2"
    grep -q "<SPDPInterval>$spdp</SPDPInterval>" "$2" || { echo "FAIL: cannot add SPDPInterval to $1"; exit 1; }
  else
    cp "$1" "$2"
  fi
  # loopback only, or no run at all
  grep -q 'NetworkInterface name="lo"' "$2" && grep -q '<AllowMulticast>false</AllowMulticast>' "$2" ||
    { echo "FAIL: $1 is not a loopback-only config"; exit 1; }
}
mkdir -p "$work/cfg"
with_spdp "$loopback" "$work/cfg/loopback.xml"
if [ -n "$pki" ]; then
  for r in $roles dock-console; do
    mkdir -p "$work/cfg/$r"
    [ -r "$pki/$r/cyclonedds.xml" ] || { echo "FAIL: $pki/$r/cyclonedds.xml missing (make the test PKI first)"; exit 1; }
    with_spdp "$pki/$r/cyclonedds.xml" "$work/cfg/$r/cyclonedds.xml"
  done
fi

launch_pid=""
cleanup() {
  [ -n "$launch_pid" ] && kill -TERM "$launch_pid" 2>/dev/null && wait "$launch_pid" 2>/dev/null
}
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
has() { grep -Eq "$1" "$2" 2>/dev/null; }
# after N REGEX FILE: a line below line N matches (what the forgery caused, not the start-up lapses)
after() { tail -n "+$(($1 + 1))" "$3" 2>/dev/null | grep -Eq "$2"; }

# give_up WHY: the run cannot go on: stop the stack (dock-launch stops its processes), say why
give_up() {
  kill -TERM "$launch_pid" 2>/dev/null
  wait "$launch_pid" 2>/dev/null
  launch_pid=""
  echo "run: FAIL: $*"
  return 1
}

# judge_rejoin CASE DIR (--supervise): the controller, cut off by the forgery, gave up after its
# step timeout and its supervisor started it again: a new participant, authenticated afresh; the
# plant bound it (a successor after a lapse) and the run completed. Judged from the recorded rows:
# lockstep byte-identical to dock-sim (the plant waited at its step); real time: zero force from
# the forgery until the new controller's commands (at least the step timeout), then its commands,
# each at most 5 periods old, to the end of the run.
judge_rejoin() {
  jc=$1 jd=$2
  n_restart=0
  [ -s "$jd/status/dock-impedance.restarts" ] && n_restart=$(wc -l <"$jd/status/dock-impedance.restarts")
  echo "dock-impedance restarted $n_restart time(s) by its supervisor (Restart=on-failure, 200 ms)"
  [ "$n_restart" -ge 1 ] || fail "the controller was never restarted (its premise: cut off, it gives up after its step timeout)"
  [ -n "$t_back" ] || fail "the plant never obeyed a restarted controller"
  [ "$rc_launch" -eq 0 ] && [ -n "$summary" ] || fail "the run did not complete after the rejoin"
  [ -s "$jd/out/trajectory.csv" ] || { fail "no trajectory.csv"; return; }
  case "$jc" in
    *lockstep)
      if cmp -s "$work/sim/trajectory.csv" "$jd/out/trajectory.csv"; then echo "trajectory.csv byte-identical to dock-sim's"
      else fail "trajectory.csv differs from dock-sim's"; fi ;;
    *realtime)
      # from the rows alone (the recorder's command log may lack the new controller's first
      # commands, matched there a moment later than at the plant): every applied command at most
      # 5 periods old (k - cmd_step)
      judged=$(awk -F, 'NR > 1 { k = NR - 2; c = $16; if (c == -1) next; n++; a = k - c; if (a > old) old = a
        if (a < 0 || a > 5) { bad++; if (!first) first = k } }
        END { printf "applied=%d oldest=%d beyond_bound=%d first_bad_row=%d", n, old, bad, first }' "$jd/out/trajectory.csv")
      case "$judged" in *"beyond_bound=0 "*) ;; *) fail "a command beyond the 5-period bound was applied: $judged" ;; esac
      # the outage: the longest run of zero-force rows; after it, rows that apply a command
      set -- $(awk -F, 'NR > 1 { if ($16 == -1) { z++; if (z > zmax) { zmax = z; after = 0 } } else { z = 0; after++ } }
        END { print zmax + 0, after + 0 }' "$jd/out/trajectory.csv")
      echo "rows: $judged; outage $1 rows at zero force, then $2 rows of the new controller's commands"
      # its length in rows is its length in ms only where the plant keeps 1 kHz: a sanitized plant
      # does not (2547 rows in a 6.2 s outage), so there the figure is the normal build's
      min_out=$((SUPERVISE_STEP_TIMEOUT_S * 1000))
      max_out=$(((SUPERVISE_STEP_TIMEOUT_S + 4) * 1000)) # + restart, start and authentication (2.6 s measured)
      if [ -z "${DOCK_SANITIZED:-}" ]; then
        [ "$1" -ge "$min_out" ] || fail "the outage was $1 rows at zero force, shorter than the controller's step timeout ($min_out)"
        [ "$1" -le "$max_out" ] || fail "the outage was $1 rows at zero force, longer than the step timeout + 4 s ($max_out)"
      fi
      [ "$2" -ge 1000 ] || fail "only $2 rows after the outage applied a command: the new controller was not obeyed" ;;
  esac
}

# run_case CASE DIR: one run; prints its lines and "run: ok|FAIL ..." last; returns 0 if it met the requirement
run_case() {
  c=$1 d=$2
  mkdir -p "$d/status"
  err="$d/launch.err"
  case "$c" in
    secure-*) sec="$work/cfg" doc_cfg="$work/cfg/dock-console/cyclonedds.xml" ;;
    *) sec="" doc_cfg="$work/cfg/loopback.xml" ;;
  esac
  # shellcheck disable=SC2046
  sup_roles=""
  [ $supervise -eq 1 ] && sup_roles="dock-impedance"
  PMD_REAL_BIN=$bin PMD_STATUS_DIR=$d/status DOCK_SEC_DIR=$sec \
    PMD_SUPERVISE=$sup_roles PMD_SUPERVISE_STEP_TIMEOUT=$SUPERVISE_STEP_TIMEOUT_S \
    timeout -k 5 100 "$bin/dock-launch" --domain "$domain" --no-plot --timeout 80 --startup-timeout 20 \
    --dds-config "$work/cfg/loopback.xml" $(replace_flags) $(flags_of "$c") --out "$d/out" >"$d/launch.txt" 2>"$err" &
  launch_pid=$!
  t_start=$(now)
  # the victim's and the plant's GUID prefixes, from discovery (dock-doctor prints them)
  imp="" plant=""
  i=0
  while [ $i -lt 20 ] && { [ -z "$imp" ] || [ -z "$plant" ]; }; do
    timeout 20 "$bin/dock-doctor" --domain "$domain" --dds-config "$doc_cfg" --listen 0.5 >"$d/doctor.txt" 2>&1
    imp=$(awk '$1 == "dock-impedance" { print $2 }' "$d/doctor.txt")
    plant=$(awk '$1 == "dock-plant" { print $2 }' "$d/doctor.txt")
    i=$((i + 1))
  done
  if [ -z "$imp" ] || [ -z "$plant" ]; then
    give_up "dock-doctor did not list dock-impedance and dock-plant: $(tail -3 "$d/doctor.txt" | tr '\n' ' ')"
    return 1
  fi
  i=0
  while [ $i -lt 300 ] && ! has "^dock-plant: RUNNING" "$err" && kill -0 "$launch_pid" 2>/dev/null; do
    sleep 0.1; i=$((i + 1))
  done
  has "^dock-plant: RUNNING" "$err" || { give_up "the plant never ran: $(tail -5 "$err" | tr '\n' ' ')"; return 1; }
  t_run=$(now)
  silent_pid=""
  if [ $silent -eq 1 ]; then
    # at 1 kHz the step is the milliseconds since the plant's RUNNING: silent until 50 ms after the
    # forgery, inside the controller's absence (0.6 s at least: the next SPDP announcement)
    quiet=$((FORGE_AFTER_S * 1000 + 50))
    env DOCK_BAD_CONST=50 DOCK_BAD_SPLIT=1 DOCK_BAD_QUIET_UNTIL=$quiet timeout 60 "$tbin/dock-bad-commander" \
      --domain "$domain" --dds-config "$work/cfg/loopback.xml" --startup-timeout 30 >/dev/null 2>"$d/silent.err" &
    silent_pid=$!
  fi
  sleep "$FORGE_AFTER_S"
  if has "impact 1 begins" "$err"; then
    give_up "contact began before the forged packet could be sent (machine too fast for the scenario)"
    return 1
  fi
  t_forge=$(now)
  n0=$(wc -l <"$err")
  "$forge" --domain "$domain" --src "$imp" --dst "$plant" >"$d/forge.txt" 2>&1 || { give_up "$(cat "$d/forge.txt")"; return 1; }
  # follow the run: when the plant loses and re-matches the controller, when each process ends
  t_safe="" t_back="" n1=$n0
  while kill -0 "$launch_pid" 2>/dev/null; do
    [ -z "$t_safe" ] && after "$n0" "^dock-plant: (SAFE: ActuatorCommand lost|ActuatorCommand lost at step)" "$err" && t_safe=$(now) && n1=$(wc -l <"$err")
    [ -n "$t_safe" ] && [ -z "$t_back" ] && after "$n1" "^dock-plant: ActuatorCommand from dock-impedance alive again" "$err" && t_back=$(now)
    sleep 0.02
  done
  wait "$launch_pid"
  rc_launch=$?
  launch_pid=""
  [ -n "$silent_pid" ] && { kill "$silent_pid" 2>/dev/null; wait "$silent_pid" 2>/dev/null; }
  t_end=$(now)
  [ -z "$t_safe" ] && after "$n0" "^dock-plant: (SAFE: ActuatorCommand lost|ActuatorCommand lost at step)" "$err" && t_safe=$t_end && n1=$n0
  [ -n "$t_safe" ] && [ -z "$t_back" ] && after "$n1" "^dock-plant: ActuatorCommand from dock-impedance alive again" "$err" && t_back=$t_end

  echo "forged: $(cat "$d/forge.txt")"
  echo "  sent $(since "$t_run" "$t_forge") s after the plant began running ($(since "$t_start" "$t_forge") s after the launch)"
  ok=1 why=""
  fail() { ok=0; why="$why; $*"; }
  verdict=$(sed -n 's/^verdict *\([A-Z_]*\).*/\1/p' "$d/launch.txt")
  summary=""
  [ -s "$d/out/summary.json" ] && summary=$(sed -n 's/.*"verdict":[[:space:]]*"\([A-Z_]*\)".*/\1/p' "$d/out/summary.json")
  ended_by_launcher=0 stopped=""
  has "^dock-launch: .*; stopping the others" "$err" && ended_by_launcher=1
  for r in $roles; do
    st="" rc="" t_r=""
    [ -s "$d/status/$r" ] && read -r rc t_r <"$d/status/$r"
    # the last line the process said about itself (its reason, or its DONE)
    last=$(grep "^$r: " "$err" | grep -vE ": (note: |ProbeSensor step [0-9]+ refused)" |
      grep -vE ": FAILED \(step [0-9]+\): see the log$" | tail -n 1 | cut -c1-200)
    what=""
    case "$r" in
      dock-plant)
        [ -n "$t_safe" ] && what="lost dock-impedance (SAFE, zero force) $(since "$t_forge" "$t_safe") s after the forgery"
        if [ -n "$t_safe" ] && awk -v a="$t_forge" -v b="$t_safe" 'BEGIN { exit !(b - a > 1.0) }'; then
          what="$what (more than 1 s: perhaps a lapse under load, not the forgery)"
        fi
        # the plain stack re-matches at the next SPDP announcement: within 1 s (DOCK_SPDP_INTERVAL), 2.5 s with margin
        case "$c" in
          lockstep | realtime)
            if [ -n "${DOCK_SANITIZED:-}" ]; then : # a sanitized build: the figure is the normal build's
            elif [ -n "$t_safe" ] && [ -z "$t_back" ]; then fail "the plant never re-matched dock-impedance"
            elif [ -n "$t_back" ] && ! awk -v a="$t_forge" -v b="$t_back" 'BEGIN { exit !(b - a <= 2.5) }'; then
              fail "the plant re-matched dock-impedance only $(since "$t_forge" "$t_back") s after the forgery (SPDP every 1 s)"
            fi ;;
        esac
        if [ -n "$t_back" ]; then what="$what, re-matched it $(since "$t_forge" "$t_back") s after the forgery"
        elif [ -n "$what" ]; then what="$what, never re-matched it"
        else what="did not lose dock-impedance"; fi
        ;;
      dock-impedance)
        n_ref=$(grep -c "^dock-impedance: ProbeSensor step [0-9]* refused" "$err")
        [ "$n_ref" -gt 0 ] && what="refused $n_ref sensor samples"
        ;;
    esac
    if [ -z "$rc" ]; then
      st="no exit status recorded (killed with its wrapper, or still running)"
      fail "$r: no exit status"
    elif [ "$rc" -ge 128 ]; then
      st="exit $rc = killed by signal $((rc - 128))$([ "$rc" -eq 139 ] && echo ' (SIGSEGV)')"
      fail "$r: killed by signal $((rc - 128))"
    else
      st="exit $rc after $(since "$t_start" "$t_r") s"
      case "$rc" in
        0) ;; # its part done (in a failed run: another process ended it with a reason, below)
        1) [ -n "$last" ] || fail "$r: exit 1 without a reason" ;;
        3) if [ $ended_by_launcher -eq 1 ]; then stopped="$stopped $r"
           else fail "$r: exit 3 (stopped by a signal)"; fi ;;
        *) fail "$r: exit $rc" ;;
      esac
    fi
    echo "$r: $st${what:+; $what}; last: ${last#"$r": }"
  done
  [ -n "$stopped" ] && echo "stopped in order by dock-launch after the failure above (SIGTERM, exit 3):$stopped"
  # a forgery that did nothing shows nothing: riding through it proves nothing (issue 23, item 6)
  [ -n "$t_safe" ] || fail "the forgery had no effect: the plant never lost dock-impedance (nothing shown)"
  if [ $silent -eq 1 ]; then
    # its premise: it spoke to the plant (refused, said once); its effect: no row applies its 50 N
    has "^dock-plant: a (second )?writer of ActuatorCommand \(dock-bad-commander\) is refused" "$err" ||
      fail "the silent writer was never heard by the plant (its premise: speaking during the controller's absence)"
    if [ -s "$d/out/trajectory.csv" ] && awk -F, 'NR > 1 && ($14 == 50 || $14 == -50) { bad++ } END { exit bad == 0 }' "$d/out/trajectory.csv"; then
      fail "a row applied the silent writer's 50 N: it commanded the actuator while the controller was gone"
    else
      echo "silent writer: spoke from step $quiet, refused; no row applies its 50 N"
    fi
  fi
  [ $supervise -eq 1 ] && judge_rejoin "$c" "$d"
  if has "did not stop within .* of SIGTERM; killing it" "$err"; then fail "dock-launch had to SIGKILL: $(grep 'killing it' "$err" | head -1)"; fi
  if has "no verdict within" "$err" || [ "$rc_launch" -eq 124 ] || [ "$rc_launch" -eq 137 ]; then fail "the run hung until the timeout"; fi
  said=$(grep -E '^dock-launch: .*(stopping|no verdict|killing)' "$err" | head -1 | cut -c1-160)
  echo "dock-launch: exit $rc_launch after $(since "$t_start" "$t_end") s${verdict:+; verdict $verdict}${said:+; ${said#dock-launch: }}"
  if [ "$rc_launch" -eq 0 ]; then
    [ -n "$summary" ] || fail "dock-launch exited 0 without a verdict in $d/out/summary.json"
    for r in $roles; do [ -s "$d/status/$r" ] && read -r rc t_r <"$d/status/$r" && [ "$rc" -ne 0 ] && fail "$r exited $rc in a completed run"; done
  elif [ "$rc_launch" -ne 1 ]; then
    fail "dock-launch exited $rc_launch"
  fi
  if [ $ok -eq 1 ]; then
    if [ "$rc_launch" -eq 0 ]; then echo "run: ok: rode through, verdict $summary"; else echo "run: ok: ended cleanly"; fi
    return 0
  fi
  echo "run: FAIL${why}"
  return 1
}

if [ $supervise -eq 1 ]; then
  case " $* " in
    *lockstep*) "$bin/dock-sim" $(flags_of lockstep | sed 's/--time lockstep //') --out "$work/sim" >"$work/sim.txt" 2>&1 ||
      { echo "FAIL: dock-sim: $(tail -1 "$work/sim.txt")"; exit 1; } ;;
  esac
fi
all_ok=1
summary_lines=""
for c in "$@"; do
  case "$c" in
    lockstep | realtime) ;;
    secure-lockstep | secure-realtime) [ -n "$pki" ] || { echo "FAIL: $c needs --pki DIR"; exit 2; } ;;
    *) echo "forged_pmd.sh: unknown case $c"; exit 2 ;;
  esac
  k=1
  while [ $k -le "$runs" ]; do
    echo "== $c, run $k of $runs, domain $domain, SPDPInterval ${spdp:-default (Cyclone: 30 s, capped at lease - 2 s = 8 s)}"
    run_case "$c" "$work/$c.$k" >"$work/$c.$k.report" 2>&1
    r=$?
    cat "$work/$c.$k.report"
    [ $r -eq 0 ] || all_ok=0
    summary_lines="$summary_lines
$c run $k: $(tail -n 1 "$work/$c.$k.report")"
    k=$((k + 1))
  done
done
echo "== summary$summary_lines"
[ $all_ok -eq 1 ] || { echo "FAIL: the stack did not ride through or end cleanly after a forged participant-message dispose"; exit 1; }
echo "ok: the stack rode through or ended cleanly in every run"
exit 0
