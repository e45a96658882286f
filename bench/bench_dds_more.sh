# Parts 5-7 of bench/bench_dds.sh (sourced by it: its put/get/calc, realtime_run, lockstep_pair and
# ddsperf_mode are used here).
#  5. --cgroup: a flight processor's budget. Each role in turn runs case F in real time (1 kHz, 20 s,
#     --rt-priority 50) in a CPU cgroup of its own with a budget per 1 ms period, the others
#     unrestricted; per role, the smallest budget of a ladder at which the run adds no deadline miss
#     beyond what the unrestricted run has over its cyclictest (issue 21, item 3).
#  6. --load: stress-ng --cpu 2 beside ddsperf and lockstep; each one's rate under load over its own rate
#     without (issue 21, item 4).
#  7. --levers: lockstep case F with one Cyclone setting or run choice changed at a time (docs/lockstep.md,
#     "Levers, measured").

cg_base=/sys/fs/cgroup/cpu
cg_ladder=${DOCK_BENCH_CG_LADDER:-3 5 7 10 15 20 30 50 70 95}   # [% of one core per 1 ms period]
cg_tries=${DOCK_BENCH_CG_TRIES:-3}                               # [-] runs per role at most
cg_roles="dock-gnc dock-impedance dock-latch-monitor dock-plant dock-recorder"

# cg_setup: the bench's group ($DOCK_BENCH_NS), 95 % of a period for its real-time tasks
cg_setup() {
  [ -w "$cg_base/cpu.rt_runtime_us" ] || die "no v1 cpu controller with real-time group scheduling at $cg_base"
  cg="$cg_base/$DOCK_BENCH_NS"
  mkdir -p "$cg" || die "cannot make the cgroup $cg"
  echo 1000 > "$cg/cpu.rt_period_us" && echo 950 > "$cg/cpu.rt_runtime_us" || die "cannot set $cg's real-time budget"
}

cg_cleanup() {
  [ -n "${cg:-}" ] && [ -d "$cg" ] || return 0
  for g in "$cg"/*/; do [ -d "$g" ] && rmdir "$g" 2>/dev/null; done
  rmdir "$cg" 2>/dev/null || echo "bench_dds: could not remove the cgroup $cg (a process still in it?)"
}

# cg_role ROLE PCT: ROLE's group with PCT % of each 1 ms period for SCHED_FIFO (cpu.rt_runtime_us) and
# the same share for normal threads (CFS: its quota cannot be below 1 ms, so its period is 10 ms);
# prints the wrapper that dock-launch --replace runs in ROLE's place: it joins the group, then execs
cg_role() {
  g="$cg/$1"; mkdir -p "$g"
  echo 1000 > "$g/cpu.rt_period_us" && echo $(($2 * 10)) > "$g/cpu.rt_runtime_us" ||
    die "cannot give $1 $2 % of the period (cpu.rt_runtime_us $(($2 * 10)))"
  echo 10000 > "$g/cpu.cfs_period_us"
  q=$(($2 * 100)); [ $q -ge 1000 ] || q=1000
  echo $q > "$g/cpu.cfs_quota_us" || die "cannot set $1's cfs quota $q"
  w="$work/cg-$1.sh"
  printf '#!/bin/sh\necho $$ > %s/cgroup.procs || exit 1\nexec %s/%s "$@"\n' "$g" "$(dirname "$launch")" "$1" > "$w"
  chmod +x "$w"; echo "$w"
}

# cg_ok LABEL: the run adds no deadline miss beyond the unrestricted run's excess over its cyclictest
cg_ok() {
  awk -v m="$(get "$1_misses")" -v c="$(get "ct_$1_late500")" -v e="$(get cg_excess)" \
    'BEGIN {x = m - c; if (x < 0) x = 0; exit !(x <= e)}'
}

part_cgroup() {
  echo "== 5. the budget per role: real time 1 kHz, case F, 20 s, --rt-priority 50, one role in a cgroup at a time"
  cg_setup
  trap 'cg_cleanup; cleanup' EXIT
  realtime_run cgbase --rt-priority 50
  ex=$(( $(get cgbase_misses) - $(get ct_cgbase_late500) )); [ $ex -ge 0 ] || ex=0
  put cg_excess $ex
  echo "unrestricted: $(get cgbase_misses) misses, cyclictest alongside $(get ct_cgbase_late500) wake-ups > 500 us:" \
       "a budget passes with at most $ex misses beyond its own cyclictest's"
  for r in $cg_roles; do
    use=$(get "cgbase_${r}_pct" || echo 0)
    n=0; found=""; tried=none
    for q in $cg_ladder; do
      awk -v q="$q" -v u="$use" 'BEGIN {exit !(q >= u)}' || continue   # below its mean use it cannot keep up
      [ $n -lt "$cg_tries" ] || break
      n=$((n + 1)); tried=$q
      w=$(cg_role "$r" "$q")
      realtime_run "cg-$r-$q" --rt-priority 50 --replace "$r=$w"
      put "cgtry_${r}_$q" "$(get "cg-$r-${q}_misses")/$(get "ct_cg-$r-${q}_late500")"
      if cg_ok "cg-$r-$q"; then found=$q; break; fi
    done
    put "cg_${r}_use" "$use"
    put "cg_${r}_fit" "${found:-none}"
    put "cg_${r}_last" "$tried"
    echo "$r: uses $use % of one core unrestricted; fits in ${found:-(none of the $n budgets tried, up to $tried)} %"
  done
  cg_cleanup
}

part_load() {
  echo "== 6. under load: stress-ng --cpu 2 beside ddsperf (listener) and lockstep case F (five processes)"
  command -v stress-ng >/dev/null 2>&1 || die "stress-ng not found (apt-get install stress-ng; see scripts/packages/bench.txt)"
  get dp_listener_tput >/dev/null || ddsperf_mode listener
  get multi_rate >/dev/null || lockstep_pair multi
  stress-ng --cpu 2 --timeout 200 --quiet > "$work/stress.txt" 2>&1 &
  st=$!; bg="$bg $st"
  sleep 1
  ddsperf_mode listener _load
  lockstep_pair multiload
  kill -TERM "$st" 2>/dev/null; wait "$st" 2>/dev/null || true
  bg=$(echo "$bg" | sed "s/ $st//")
  put load_dp "$(calc %.2f "$(get dp_listener_load_tput) / $(get dp_listener_tput)")"
  put load_ls "$(calc %.2f "$(get multiload_rate) / $(get multi_rate)")"
  echo "under stress-ng --cpu 2: ddsperf keeps $(get load_dp) of its round trips/s, lockstep $(get load_ls) of its steps/s"
}

# lever_run NAME XML [FLAGS]: lockstep with XML (Cyclone elements of a <Domain>) in a config given after
# the loopback one (dock-launch --dds-config adds its file after $CYCLONEDDS_URI), and FLAGS
lever_run() {
  name=$1 xml=$2; shift 2
  if [ -n "$xml" ]; then
    printf '<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">%s</Domain></CycloneDDS>\n' "$xml" > "$work/lever-$name.xml"
    lv_env="CYCLONEDDS_URI=file://$config" lv_config="$work/lever-$name.xml"
  else
    lv_env="DOCK_BENCH_LEVER=none" lv_config=$config
  fi
  if ( export "$lv_env"; config=$lv_config; lockstep_pair "lv_$name" "$@" ) > "$work/lever-$name.txt" 2>&1; then
    grep "^lv_$name: " "$work/lever-$name.txt"
  else
    put "lv_${name}_rate" failed
    echo "lever $name: the run failed:"; tail -n 4 "$work/lever-$name.txt"
  fi
}

part_levers() {
  echo "== 7. levers: lockstep case F, five processes, one change at a time"
  # the machine is shared: the unchanged run first and last, so that a drift of the load shows.
  # Not here: Internal/WriteBatch (0.10.2's name for writer batching): without a dds_write_flush per
  # step a batch goes out only with the next heartbeat, about 40 steps/s (docs/lockstep.md).
  lever_run base ""
  ( launch=$root/bench/launch_no_recorder.sh; lever_run no_recorder "" )
  lever_run one_recv_thread "<Internal><MultipleReceiveThreads>false</MultipleReceiveThreads></Internal>"
  lever_run hb_1s "<Internal><HeartbeatInterval>1s</HeartbeatInterval></Internal>"
  lever_run hb_10ms "<Internal><HeartbeatInterval>10ms</HeartbeatInterval></Internal>"
  lever_run base_again ""
}
