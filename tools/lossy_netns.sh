#!/usr/bin/env bash
# Runs a command inside a network namespace of its own whose loopback drops a share of every UDP
# datagram (nftables, docs/faults.md): a whole launch that loses messages, isolated from the
# machine's network. See docs/faults.md. Needs root, iproute2 and nftables.
set -uo pipefail
readonly me=lossy_netns

usage() {
  cat <<'TXT'
usage: tools/lossy_netns.sh --loss PERCENT [--name NS] -- COMMAND [ARG...]

Makes the network namespace NS (default concord_loss_<pid>) with its loopback up, multicast on and
a multicast route (224.0.0.0/4), and an nftables rule on the input hook that drops PERCENT % of the
UDP datagrams at random (numgen random mod 1000 < 10 PERCENT); runs COMMAND in it; prints how many
datagrams arrived and how many were dropped; deletes the namespace. Its exit status is COMMAND's.

  --loss PERCENT   share of UDP datagrams to drop, 0 to 100 (0.1 steps)
  --name NS        the namespace's name (it must not exist)

Exit status: COMMAND's, or 2 bad usage, 77 not root (nothing done), 70 the namespace or its rule
could not be made.
TXT
}

loss=
name=concord_loss_$$
while (($# > 0)); do
  case $1 in
    --loss) loss=${2:-}; shift 2 ;;
    --loss=*) loss=${1#*=}; shift ;;
    --name) name=${2:-}; shift 2 ;;
    --name=*) name=${1#*=}; shift ;;
    --help | -h) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "$me: unknown argument '$1' (--help for usage)" >&2; exit 2 ;;
  esac
done
(($# > 0)) || { echo "$me: no command given (--help for usage)" >&2; exit 2; }
[[ $loss =~ ^([0-9]+([.][0-9]*)?|[.][0-9]+)$ ]] && awk -v l="$loss" 'BEGIN { exit !(l <= 100) }' ||
  { echo "$me: --loss '$loss': must be a percentage from 0 to 100" >&2; exit 2; }
((EUID == 0)) || { echo "$me: needs root (network namespaces and nftables)" >&2; exit 77; }
for tool in ip nft; do
  command -v "$tool" >/dev/null || {
    echo "$me: $tool not found (Debian packages iproute2 and nftables; tools/setup.sh installs them)" >&2
    exit 70
  }
done
permille=$(awk -v l="$loss" 'BEGIN { printf "%d", l * 10 + 0.5 }')

ip netns add "$name" || { echo "$me: cannot create the network namespace $name" >&2; exit 70; }
trap 'ip netns del "$name" 2>/dev/null' EXIT
in_ns() { ip netns exec "$name" "$@"; }
if ! in_ns ip link set lo up || ! in_ns ip link set lo multicast on ||
  ! in_ns ip route add 224.0.0.0/4 dev lo; then
  echo "$me: cannot set up the loopback of $name" >&2
  exit 70
fi
if ! in_ns nft -f - <<NFT; then
table inet concord_loss {
  chain input {
    type filter hook input priority 0; policy accept;
    meta l4proto udp counter
    meta l4proto udp numgen random mod 1000 < $permille counter drop
  }
}
NFT
  echo "$me: cannot install the nftables rule in $name" >&2
  exit 70
fi
echo "$me: namespace $name drops $loss % of the UDP datagrams; running: $*"
in_ns "$@"
rc=$?
# The two counters: every UDP datagram, then the dropped ones.
mapfile -t counts < <(in_ns nft list chain inet concord_loss input | sed -n 's/.*counter packets \([0-9]*\).*/\1/p')
total=${counts[0]:-0}
dropped=${counts[1]:-0}
share=$(awk -v d="$dropped" -v t="$total" 'BEGIN { printf "%.2f", (t > 0) ? 100 * d / t : 0 }')
echo "$me: $dropped of $total UDP datagrams dropped ($share %)"
exit "$rc"
