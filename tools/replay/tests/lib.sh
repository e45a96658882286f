# Shared by the dock-replay tests: record a lockstep run, replay it to a live component.
# Every process runs with CYCLONEDDS_URI empty (the test's environment): the built-in
# loopback-only config, never Cyclone's default.

# record BIN DIR DOMAIN [SCENARIO_FLAG]...: dock-launch's lockstep case F into DIR
record() {
  _bin=$1 _dir=$2 _dom=$3
  shift 3
  rm -rf "$_dir"
  timeout 120 "$_bin/dock-launch" --domain "$_dom" --no-plot "$@" --out "$_dir" >"$_dir.launch.out" 2>"$_dir.launch.err" ||
    { echo "FAIL: dock-launch $* exited $?"; tail -n 20 "$_dir.launch.err"; exit 1; }
  [ -f "$_dir/recording.h5" ] || { echo "FAIL: no $_dir/recording.h5"; exit 1; }
}

# replay BIN WORK NAME DOMAIN ROLE RECORDING [DOCK_REPLAY_FLAG]...: starts a live ROLE on DOMAIN,
# runs dock-replay RECORDING against it; sets replay_rc, comp_rc, and WORK/NAME.{out,err,comp.err}
replay() {
  _bin=$1 _work=$2 _name=$3 _dom=$4 _role=$5 _rec=$6
  shift 6
  timeout 120 "$_bin/$_role" --domain "$_dom" --time lockstep >"$_work/$_name.comp.out" 2>"$_work/$_name.comp.err" &
  _pid=$!
  timeout 120 "$_bin/dock-replay" "$_rec" --role "$_role" --domain "$_dom" --json "$_work/$_name.json" "$@" \
    >"$_work/$_name.out" 2>"$_work/$_name.err"
  replay_rc=$?
  # a replay that ended early leaves the component waiting: its step timeout (10 s) ends it
  wait $_pid
  comp_rc=$?
  echo "dock-replay exit $replay_rc, $_role exit $comp_rc: $(cat "$_work/$_name.out")"
}
