#!/usr/bin/env bash
# The emulated armel agent's CPU and peak RSS per DDS link preset (lan vs wifi), under
# qemu-arm-static -cpu arm1176, over TCP to native gateway processes (as armel.edge_trainer_dds).
# A bench command, not a test: it prints one line per run.
#   tests/pi/link_cost.sh [DOMAIN]   (needs build/ and scripts/build-pi.sh's build-armel/)
#   busy: plugtherm-sim --distributed, 1 zone x 3 winter days in lockstep (the agent asks the
#         trainer for each daily retrain); idle: the agent in real time with no reading for 60 s
#         beside a native trainer and dashboard (discovery and liveliness only: its first hold
#         would come after stale_periods periods).
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd) B=$ROOT/build/bin EDGE=$ROOT/build-armel/bin/plugtherm-edge SYSROOT=$ROOT/.cache/armel/sysroot
DATA=$ROOT/zone_sim/data DOMAIN=${1:-226} OUT=$(mktemp -d)
PORT=$((7600 + DOMAIN))
mkdir -p $OUT
sed -e "s|192.0.2.10|127.0.0.1|" -e "s|<port>7600</port>|<port>$PORT</port>|" $ROOT/deploy/dds/tcp_edge.xml > $OUT/edge.xml
sed -e "s|192.0.2.1<|127.0.0.1<|g" -e "s|192.0.2.10|127.0.0.1|" -e "s|>7600<|>$PORT<|" $ROOT/deploy/dds/tcp_gateway.xml > $OUT/gateway.xml
export FASTRTPS_DEFAULT_PROFILES_FILE=$OUT/gateway.xml
# Samples the emulated agent (qemu running EDGE with --domain DOMAIN) every 0.2 s until it exits:
# its CPU seconds (user + system) and peak RSS (VmHWM), the last sample written to $1.
sample() {
  local pid="" t=0
  while [ -z "$pid" ] && [ $t -lt 300 ]; do pid=$(pgrep -f "qemu-arm-static -cpu arm1176 -L $SYSROOT $EDGE" | head -1); sleep 0.1; t=$((t+1)); done
  [ -n "$pid" ] || { echo "no agent" > $1; return; }
  local tck=$(getconf CLK_TCK)
  while [ -e /proc/$pid/stat ]; do
    local st=$(cat /proc/$pid/stat 2>/dev/null) hwm=$(awk '/VmHWM/{print $2}' /proc/$pid/status 2>/dev/null)
    [ -n "$st" ] && [ -n "$hwm" ] && echo "$st" | awk -v h=$hwm -v t=$tck '{printf "cpu_s %.2f rss_kb %d\n", ($14+$15)/t, h}' > $1.tmp && mv $1.tmp $1
    sleep 0.2
  done
}
busy() {  # LINK REP
  local W=$OUT/busy_$1_$2; rm -rf $W; mkdir -p $W/bin
  cp $B/plugtherm-sim $W/bin/; ln -s $B/plugtherm-trainer $W/bin/plugtherm-trainer
  cat > $W/bin/plugtherm-edge <<SH
#!/bin/sh
FASTRTPS_DEFAULT_PROFILES_FILE=$OUT/edge.xml exec qemu-arm-static -cpu arm1176 -L $SYSROOT $EDGE "\$@" --link $1
SH
  chmod 755 $W/bin/plugtherm-edge
  sample $W/time.txt & local sa=$!
  $W/bin/plugtherm-sim run --building $DATA/buildings/athens_office.toml --weather $DATA/weather/GRC_Athens.167160_IWEC.epw \
    --season winter --controller nfq --zones 1 --days 3 --seed 1 --json $W/run.json --distributed --domain $DOMAIN --state-dir $W/state > $W/sim.log 2>&1
  local rc=$?; wait $sa
  echo "busy $1 rep $2 rc=$rc $(cat $W/time.txt) $(grep -o '"energy_kwh": [0-9.]*' $W/run.json)"
}
idle() {  # LINK REP
  local W=$OUT/idle_$1_$2; rm -rf $W; mkdir -p $W
  $B/plugtherm-trainer --domain $DOMAIN --state-dir $W/trainer > $W/trainer.log 2>&1 & local tr=$!
  $B/plugtherm-dash --domain $DOMAIN watch --timeout 70 > $W/watch.txt 2>&1 & local da=$!
  sample $W/time.txt & local sa=$!
  FASTRTPS_DEFAULT_PROFILES_FILE=$OUT/edge.xml qemu-arm-static -cpu arm1176 -L $SYSROOT $EDGE \
    --zone zone0 --domain $DOMAIN --trainer remote --state-dir $W/edge --link $1 > $W/edge.log 2>&1 & local ed=$!
  sleep 60
  pkill -TERM -f "qemu-arm-static -cpu arm1176 -L $SYSROOT $EDGE --zone zone0 --domain $DOMAIN" ; wait $ed
  wait $sa; kill $tr $da 2>/dev/null; wait $tr $da 2>/dev/null
  echo "idle $1 rep $2 $(cat $W/time.txt)"
}
for rep in 1 2 3; do for link in lan wifi; do busy $link $rep; done; done
for rep in 1 2; do for link in lan wifi; do idle $link $rep; done; done
rm -rf "$OUT"
