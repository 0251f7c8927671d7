#!/usr/bin/env bash
# Emulated hosts for deployment tests: one network namespace per host, each joined by a veth
# pair to a namespace of its own (imp-sw), so the root namespace gets no new interface, address
# or route. Every host has lo up and eth0 = HOST_ADDR/24:
#   10.77.0.X  bridged: the veth peer joins bridge br0 in imp-sw (one LAN, multicast works);
#   10.77.N.2  routed (N = 1..254): the veth peer is r-NAME = 10.77.N.1/24 in imp-sw, which
#              forwards between hosts (unicast only) and where deploy/link_relay.py can sit.
#
#   hosts.sh create NAME[=ADDR]...   idempotent; default ADDR = 10.77.0.<position + 1>
#   hosts.sh destroy NAME...|--all   kills what runs inside, removes the namespaces (idempotent)
#   hosts.sh status [NAME...]        one line per host: namespace, address, link state
#   hosts.sh link NAME up|down       takes a host's link down or up (fault injection)
#
# Namespace of host NAME: imp-NAME. Needs root and iproute2 (`ip netns`).
# IMP_NETNS_PREFIX (default "imp-") renames every namespace (PREFIXNAME, PREFIXsw) and keeps a
# marker directory of its own, so that independent test suites can run side by side.
set -euo pipefail

readonly prefix="${IMP_NETNS_PREFIX:-imp-}"
[[ "$prefix" =~ ^[a-z][a-z0-9]{0,5}-$ ]] || { echo "hosts.sh: IMP_NETNS_PREFIX '$prefix' must match [a-z][a-z0-9]{0,5}-" >&2; exit 2; }
readonly switch_ns="${prefix}sw"
readonly subnet="10.77.0"
marker_dir="/run/imp_hosts"  # one file per host created by this script
[ "$prefix" = "imp-" ] || marker_dir="/run/imp_hosts_${prefix%-}"
readonly marker_dir

die() { echo "hosts.sh: $*" >&2; exit 2; }
ns_exists() { ip netns list | awk '{print $1}' | grep -qx "$1"; }
check_name() {
  [[ "$1" =~ ^[a-z][a-z0-9]{0,9}$ ]] || die "host name '$1' must match [a-z][a-z0-9]{0,9}"
}
check_addr() {
  if [[ "$1" =~ ^10\.77\.0\.([0-9]{1,3})$ ]] && ((BASH_REMATCH[1] >= 1 && BASH_REMATCH[1] <= 254)); then
    return
  fi
  [[ "$1" =~ ^10\.77\.([0-9]{1,3})\.2$ ]] && ((BASH_REMATCH[1] >= 1 && BASH_REMATCH[1] <= 254)) ||
    die "address '$1' is neither 10.77.0.1..254 (bridged) nor 10.77.1..254.2 (routed)"
}

ensure_switch() {
  ns_exists "$switch_ns" || ip netns add "$switch_ns"
  ip -n "$switch_ns" link set lo up
  ip -n "$switch_ns" link show br0 >/dev/null 2>&1 ||
    ip -n "$switch_ns" link add br0 type bridge
  ip -n "$switch_ns" link set br0 up
}

create_host() {
  local name="$1" addr="$2" ns="${prefix}$1" port="p-$1" net="${2%.*}"
  [ "$net" = "$subnet" ] || port="r-$1"
  ensure_switch
  ns_exists "$ns" || ip netns add "$ns"
  mkdir -p "$marker_dir"
  echo "$addr" >"$marker_dir/$name"
  ip -n "$ns" link set lo up
  if ! ip -n "$ns" link show eth0 >/dev/null 2>&1; then
    ip -n "$switch_ns" link del "$port" 2>/dev/null || true  # half-built pair of a failed run
    ip -n "$switch_ns" link add "$port" type veth peer name eth0 netns "$ns"
  fi
  ip -n "$ns" addr flush dev eth0
  ip -n "$ns" addr add "$addr/24" dev eth0
  ip -n "$ns" link set eth0 up multicast on
  if [ "$net" = "$subnet" ]; then
    ip -n "$switch_ns" link set "$port" master br0 up
    # Multicast discovery (239.255.0.1) leaves through eth0; there is no default route.
    ip -n "$ns" route replace 224.0.0.0/4 dev eth0
  else
    ip -n "$switch_ns" addr flush dev "$port"
    ip -n "$switch_ns" addr add "$net.1/24" dev "$port"
    ip -n "$switch_ns" link set "$port" up
    ip netns exec "$switch_ns" sh -c 'echo 1 >/proc/sys/net/ipv4/ip_forward'
    ip -n "$ns" route replace 10.77.0.0/16 via "$net.1" dev eth0
  fi
}

destroy_host() {
  local name="$1" ns="${prefix}$1"
  if ns_exists "$ns"; then
    local pids
    pids="$(ip netns pids "$ns" || true)"
    if [ -n "$pids" ]; then
      kill -TERM $pids 2>/dev/null || true
      for pid in $pids; do timeout 5 tail --pid="$pid" -f /dev/null || true; done
      pids="$(ip netns pids "$ns" || true)"
      [ -n "$pids" ] && kill -KILL $pids 2>/dev/null || true
    fi
    ip netns del "$ns"
  fi
  if ns_exists "$switch_ns"; then
    ip -n "$switch_ns" link del "p-$name" 2>/dev/null || true
    ip -n "$switch_ns" link del "r-$name" 2>/dev/null || true
  fi
  rm -f "$marker_dir/$name"
}

remove_switch_if_unused() {
  if [ -z "$(ls -A "$marker_dir" 2>/dev/null)" ] && ns_exists "$switch_ns"; then
    local pids  # a link relay (deploy/link_relay.py) still running there
    pids="$(ip netns pids "$switch_ns" || true)"
    [ -n "$pids" ] && kill -KILL $pids 2>/dev/null || true
    ip netns del "$switch_ns"
  fi
  rmdir "$marker_dir" 2>/dev/null || true
}

status_host() {
  local name="$1" ns="${prefix}$1"
  if ! ns_exists "$ns"; then
    echo "$name absent"
    return 1
  fi
  local addr state
  addr="$(ip -n "$ns" -4 -o addr show dev eth0 2>/dev/null | awk '{print $4}')"
  state="$(ip -n "$ns" -o link show eth0 2>/dev/null | grep -o 'state [A-Z]*' | cut -d' ' -f2)"
  echo "$name netns=$ns address=${addr:-none} link=${state:-missing}" \
    "processes=$(ip netns pids "$ns" | wc -l)"
}

[ "$(id -u)" -eq 0 ] || die "must run as root"
command -v ip >/dev/null && ip netns list >/dev/null 2>&1 || die "'ip netns' is not available"
[ $# -ge 1 ] || die "usage: hosts.sh create|destroy|status|link NAME..."
cmd="$1"
shift
case "$cmd" in
  create)
    [ $# -ge 1 ] || die "create: no host named"
    position=0
    for spec in "$@"; do
      position=$((position + 1))
      name="${spec%%=*}"
      addr="${subnet}.${position}"
      [[ "$spec" == *=* ]] && addr="${spec#*=}"
      check_name "$name"
      check_addr "$addr"
      if ! create_host "$name" "$addr"; then
        destroy_host "$name"
        die "create: host '$name' failed and was removed"
      fi
    done
    ;;
  destroy)
    names=("$@")
    if [ "${1:-}" = "--all" ]; then
      mapfile -t names < <(ls "$marker_dir" 2>/dev/null || true)
    fi
    for name in "${names[@]}"; do
      check_name "$name"
      destroy_host "$name"
    done
    remove_switch_if_unused
    ;;
  status)
    names=("$@")
    [ $# -eq 0 ] && mapfile -t names < <(ls "$marker_dir" 2>/dev/null || true)
    rc=0
    for name in "${names[@]}"; do status_host "$name" || rc=1; done
    exit $rc
    ;;
  link)
    [ $# -eq 2 ] && [[ "$2" =~ ^(up|down)$ ]] || die "usage: hosts.sh link NAME up|down"
    check_name "$1"
    ns_exists "${prefix}$1" || die "link: host '$1' does not exist"
    ip -n "${prefix}$1" link set eth0 "$2"
    ;;
  *) die "unknown command '$cmd' (create, destroy, status, link)" ;;
esac
