# Sourced by the interop tests: re-run the calling script inside a network namespace of its own,
# with only its own loopback up, so that nothing Fast DDS sends (multicast included) leaves it.
# The namespace is removed on every exit path; processes still in it are stopped by their pid.
# Usage (at the top of a script, after setting $domain):  . "$here/netns.sh"; in_netns "$0" "$@"
in_netns() {
  [ -n "${DOCK_IN_NETNS:-}" ] && return 0
  . "$here/../skip.sh"
  [ "$(id -u)" -eq 0 ] || dock_skip "network namespaces need root"
  command -v ip >/dev/null || { echo "FAIL: ip (iproute2) is not installed (scripts/packages/interop.txt)"; exit 1; }
  ns="dock-iop-${domain}-$$"
  # a namespace of a test killed outright (no trap ran) whose owner pid is gone: stale
  for old in $(ip netns list 2>/dev/null | cut -d' ' -f1 | grep '^dock-iop-[0-9]*-[0-9]*$'); do
    kill -0 "${old##*-}" 2>/dev/null || ip netns del "$old" 2>/dev/null
  done
  ip netns add "$ns" || { echo "FAIL: cannot create network namespace $ns"; exit 1; }
  trap 'for p in $(ip netns pids "$ns" 2>/dev/null); do kill -9 "$p" 2>/dev/null; done; ip netns del "$ns" 2>/dev/null' EXIT
  trap 'exit 1' HUP INT TERM
  ip netns exec "$ns" ip link set lo up || exit 1
  script=$1
  shift
  DOCK_IN_NETNS=$ns ip netns exec "$ns" sh "$script" "$@"
  exit $?
}

# Wait (at most 30 s) until the Fast DDS peer PID has logged "subscribed" into ERR, or has ended:
# the plant does not wait for a peer, so the stack starts only once the peer's readers exist (a
# sanitized peer takes seconds to start).  Usage: wait_peer_subscribed ERR PID
wait_peer_subscribed() {
  for _ in $(seq 1 300); do
    grep -q "subscribed" "$1" 2>/dev/null && return 0
    kill -0 "$2" 2>/dev/null || return 0
    sleep 0.1
  done
}
