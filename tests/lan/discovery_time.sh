#!/usr/bin/env bash
# Bench command (not a test): seconds from the start of a distributed run of ZONES zones until
# every agent has answered its first state, i.e. the simulator, trainer and ZONES agents have
# discovered each other and matched; RUNS runs each with the loopback default (UDP, unicast to
# every participant slot) and with deploy/dds/discovery_client.xml through `fastdds discovery`.
# One private network namespace (root), so that the server's port is nobody else's.
#   discovery_time.sh SIM DATA OUT DOMAIN [ZONES=16] [RUNS=3]
set -euo pipefail
SIM=$1 DATA=$2 OUT=$3 DOMAIN=$4 ZONES=${5:-16} RUNS=${6:-3}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] || { echo "skipped: needs root (a network namespace)"; exit 77; }
NS=pt$DOMAIN-$$-disc
ip netns add "$NS"
trap 'ip netns pids "$NS" | xargs -r kill -9 2> /dev/null; ip netns del "$NS"' EXIT
ip -n "$NS" link set lo up
rm -rf "$OUT" && mkdir -p "$OUT"
sed "s/192\.0\.2\.1\b/127.0.0.1/" "$SRC/deploy/dds/discovery_client.xml" > "$OUT/client.xml"
first_answers() { # seconds until every zone answered once (the run is stopped then)
  local state=$1 t0 z n
  t0=$(date +%s.%N)
  shift
  ip netns exec "$NS" env "$@" "$SIM" run --building "$DATA/buildings/athens_office.toml" \
    --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw" --season winter --controller nfq --zones "$ZONES" --days 1 \
    --seed 3 --json "$state.json" --distributed --domain "$DOMAIN" --state-dir "$state" 2> "$state.log" &
  local sim=$!
  while kill -0 $sim 2> /dev/null; do
    n=0
    for ((z = 0; z < ZONES; z++)); do
      [ "$(sqlite3 -cmd ".timeout 500" "$state/zone$z/book.sqlite" "SELECT COUNT(*) FROM answers" 2> /dev/null || echo 0)" -gt 0 ] && n=$((n + 1))
    done
    ((n == ZONES)) && break
    sleep 0.05
  done
  awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.2f\n", a - b }'
  kill $sim 2> /dev/null || true
  wait $sim 2> /dev/null || true
}
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
for r in $(seq 1 "$RUNS"); do first_answers "$OUT/loopback$r" PLUGTHERM_UNUSED=1; done > "$OUT/loopback.txt"
ip netns exec "$NS" fastdds discovery -i 0 -l 127.0.0.1 -p 11811 > "$OUT/server.log" 2>&1 &
sleep 0.5
for r in $(seq 1 "$RUNS"); do first_answers "$OUT/server$r" FASTRTPS_DEFAULT_PROFILES_FILE="$OUT/client.xml"; done > "$OUT/server.txt"
echo "$ZONES zones, every agent answered its first state after (s, $RUNS runs):"
echo "  loopback default:        $(tr '\n' ' ' < "$OUT/loopback.txt") median $(median < "$OUT/loopback.txt")"
echo "  discovery_client.xml:    $(tr '\n' ' ' < "$OUT/server.txt") median $(median < "$OUT/server.txt")"
