# Sourced by the LAN tests: hosts as network namespaces on one bridge.
#   lan_hosts_up PREFIX HOST...   the bridge in PREFIXlan, and per HOST a namespace PREFIXHOST whose
#                                 eth0 sits on it at ${ADDR[HOST]}/24 with the RTPS multicast route
#   lan_hosts_down PREFIX HOST... kills whatever still runs in them and deletes them (and the bridge)
# ADDR is the caller's associative array of each host's address.
lan_hosts_up() {
  local p=$1 h
  shift
  ip netns add "${p}lan"
  ip -n "${p}lan" link add br0 type bridge mcast_snooping 0
  ip -n "${p}lan" link set br0 up
  for h in "$@"; do
    ip netns add "$p$h"
    ip -n "$p$h" link set lo up
    ip -n "${p}lan" link add "p-$h" type veth peer name eth0 netns "$p$h"
    ip -n "${p}lan" link set "p-$h" master br0 up
    ip -n "$p$h" addr add "${ADDR[$h]}/24" dev eth0
    ip -n "$p$h" link set eth0 up
    ip -n "$p$h" route add 224.0.0.0/4 dev eth0
  done
}

lan_hosts_down() {
  local p=$1 h
  shift
  for h in "$@" lan; do
    ip netns pids "$p$h" 2> /dev/null | xargs -r kill -9 2> /dev/null || true
    ip netns del "$p$h" 2> /dev/null || true
  done
}
