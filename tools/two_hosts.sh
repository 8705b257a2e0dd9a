#!/usr/bin/env bash
# Runs one launch across two network namespaces that stand for two computers (docs/faults.md):
# the solvers in one, the simulator, the coordinator and the logger in the other, joined by a veth
# pair with link-local addresses, or, with --delay, through a third namespace whose relay
# (concord_delay_relay) forwards the LCM group's datagrams after a delay each way. Nothing leaves
# the namespaces. See docs/faults.md. Needs root and iproute2.
set -uo pipefail
readonly me=two_hosts
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
readonly root
readonly build=${CONCORD_BUILD_DIR:-$root/build}

usage() {
  cat <<'TXT'
usage: tools/two_hosts.sh [--delay MS] [--port P] [--] [tools/launch.sh options...]

Makes two network namespaces, "host A" (simulator, coordinator, logger: the launch itself) and
"host B" (the solvers, launch.sh --solver-netns), each with its loopback up and a multicast route
224.0.0.0/4 on its link to the other, and runs tools/launch.sh in host A with the LCM URL
udpm://239.255.76.67:P?ttl=1 (ttl 1: the datagrams cross one link). Without --delay the hosts are
joined by one veth pair (169.254.10.1 and .2); with --delay MS a third namespace between them
runs concord_delay_relay, which forwards the group's datagrams each way after MS milliseconds
(169.254.10.0/24 to A, 169.254.20.0/24 to B). The namespaces are deleted at the end.

  --delay MS   one-way delay of the hop, ms (0.1 steps; default: none, a direct link)
  --port P     the LCM port (default 7800 + this script's pid modulo 100)

Example: tools/two_hosts.sh --delay 1 --clock realtime --duration 10
Exit status: the launch's (tools/launch.sh --help), or 2 bad usage, 77 not root (nothing done),
70 a namespace, link or the relay could not be set up.
TXT
}

delay=
port=$((7800 + $$ % 100))
launch_args=()
while (($# > 0)); do
  case $1 in
    --delay) delay=${2:-}; shift 2 ;;
    --delay=*) delay=${1#*=}; shift ;;
    --port) port=${2:-}; shift 2 ;;
    --port=*) port=${1#*=}; shift ;;
    --help | -h) usage; exit 0 ;;
    --) shift; launch_args+=("$@"); break ;;
    *) launch_args+=("$1"); shift ;;
  esac
done
if [[ -n $delay ]] && ! [[ $delay =~ ^([0-9]+([.][0-9]*)?|[.][0-9]+)$ ]]; then
  echo "$me: --delay '$delay': must be a number of milliseconds >= 0" >&2
  exit 2
fi
[[ $port =~ ^[0-9]+$ ]] && ((port >= 1024 && port <= 65535)) ||
  { echo "$me: --port '$port': must be a port from 1024 to 65535" >&2; exit 2; }
for a in "${launch_args[@]}"; do
  case $a in
    --lcm-url* | --solver-netns*) echo "$me: $a is set by this script" >&2; exit 2 ;;
  esac
done
((EUID == 0)) || { echo "$me: needs root (network namespaces)" >&2; exit 77; }
command -v ip >/dev/null || { echo "$me: ip not found (Debian package iproute2)" >&2; exit 70; }
relay_exe=$build/tools/concord_delay_relay
if [[ -n $delay && ! -x $relay_exe ]]; then
  echo "$me: $relay_exe not built (tools/build.sh)" >&2
  exit 70
fi

host_a=concord_a_$$
host_b=concord_b_$$
hop=concord_hop_$$
made=()
relay_pid=
cleanup() {
  [[ -n $relay_pid ]] && kill -TERM "$relay_pid" 2>/dev/null && wait "$relay_pid" 2>/dev/null
  for ns in "${made[@]}"; do ip netns del "$ns" 2>/dev/null; done
}
trap cleanup EXIT
trap 'exit 130' INT TERM
setup_failed() {
  echo "$me: $*" >&2
  exit 70
}
in_ns() {
  local ns=$1
  shift
  ip netns exec "$ns" "$@"
}
make_ns() {
  ip netns add "$1" || setup_failed "cannot create the network namespace $1"
  made+=("$1")
  in_ns "$1" ip link set lo up || setup_failed "cannot bring up the loopback of $1"
}
# An end of a veth pair: moved into its namespace, addressed, up.
address_end() { # NS IFACE ADDR/LEN
  ip link set "$2" netns "$1" &&
    in_ns "$1" ip addr add "$3" dev "$2" &&
    in_ns "$1" ip link set "$2" up
}
multicast_via() { in_ns "$1" ip route add 224.0.0.0/4 dev "$2"; }

make_ns "$host_a"
make_ns "$host_b"
if [[ -z $delay ]]; then
  ip link add ca$$ type veth peer name cb$$ || setup_failed "cannot create the veth pair"
  address_end "$host_a" ca$$ 169.254.10.1/24 && address_end "$host_b" cb$$ 169.254.10.2/24 &&
    multicast_via "$host_a" ca$$ && multicast_via "$host_b" cb$$ ||
    setup_failed "cannot set up the link between $host_a and $host_b"
  link="a direct veth link"
else
  make_ns "$hop"
  ip link add ca$$ type veth peer name ra$$ && ip link add cb$$ type veth peer name rb$$ ||
    setup_failed "cannot create the veth pairs"
  address_end "$host_a" ca$$ 169.254.10.1/24 && address_end "$hop" ra$$ 169.254.10.254/24 &&
    address_end "$host_b" cb$$ 169.254.20.2/24 && address_end "$hop" rb$$ 169.254.20.254/24 &&
    multicast_via "$host_a" ca$$ && multicast_via "$host_b" cb$$ ||
    setup_failed "cannot set up the links through $hop"
  relay_log=$(mktemp -t concord_relay.XXXXXX)
  # ip netns exec (not the in_ns function, which would fork a subshell): $! is the relay itself.
  ip netns exec "$hop" "$relay_exe" --a ra$$ --b rb$$ --port "$port" --delay-ms "$delay" >"$relay_log" 2>&1 &
  relay_pid=$!
  sleep 0.3
  kill -0 "$relay_pid" 2>/dev/null || { cat "$relay_log" >&2; setup_failed "the relay did not start"; }
  link="a relay delaying each way by $delay ms"
fi

url="udpm://239.255.76.67:$port?ttl=1"
echo "$me: host A $host_a (simulator, coordinator, logger), host B $host_b (solvers), $link; LCM $url"
in_ns "$host_a" "$root/tools/launch.sh" --lcm-url "$url" --solver-netns "$host_b" "${launch_args[@]}"
rc=$?
if [[ -n $relay_pid ]]; then
  kill -TERM "$relay_pid" 2>/dev/null
  wait "$relay_pid" 2>/dev/null
  relay_pid=
  sed "s/^/$me: /" "$relay_log"
  rm -f "$relay_log"
fi
exit "$rc"
