#!/usr/bin/env bash
# How a distributed run fares when one of its trainers freezes beyond its lease and comes back:
# a loopback run of ZONES zones (64) with 3 trainers; BEFORE_S (60) seconds in, trainer1 is
# stopped with SIGSTOP for FREEZE_S (30, beyond the 20 s loopback lease), then let go; the
# script prints the steps done (the highest sequence in the trainers' books) every 10 s for
# WATCH_S (170) more seconds and the rate after the release. A measurement, not a test: the
# README quotes it for latched and volatile watermarks.
#   scripts/trainer-freeze.sh build/bin/plugtherm-sim zone_sim/data OUT [DOMAIN]
set -euo pipefail
SIM=$1 DATA=$2 OUT=$3 DOMAIN=${4:-152}
ZONES=${ZONES:-64} BEFORE_S=${BEFORE_S:-60} FREEZE_S=${FREEZE_S:-30} WATCH_S=${WATCH_S:-170}
rm -rf "$OUT" && mkdir -p "$OUT"
"$SIM" run --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw" \
  --season winter --controller nfq --seed 3 --zones "$ZONES" --days 3 --distributed --domain "$DOMAIN" \
  --state-dir "$OUT/state" --trainers 3 --json "$OUT/run.json" > "$OUT/run.out" 2> "$OUT/run.log" &
sim=$!
trap 'kill $sim 2> /dev/null; wait $sim 2> /dev/null || true' EXIT
steps() {
  for t in 0 1 2; do
    sqlite3 -cmd ".timeout 2000" "$OUT/state/trainer$t/book.sqlite" "SELECT COALESCE(MAX(seq), 0) FROM transitions" 2> /dev/null || echo 0
  done | sort -n | tail -1
}
t0=$(date +%s)
sleep "$BEFORE_S"
trainer1=$(pgrep -f "plugtherm-trainer .*--id trainer1" | head -1)
[ -n "$trainer1" ] || { echo "no trainer1 running"; exit 1; }
kill -STOP "$trainer1"
sleep "$FREEZE_S"
kill -CONT "$trainer1"
released=$(steps) at=$(date +%s)
echo "trainer1 frozen at $BEFORE_S s for $FREEZE_S s; released at step $released"
for ((i = 0; i < WATCH_S / 10; i++)); do
  sleep 10
  kill -0 $sim 2> /dev/null || { echo "the run ended"; break; }
  echo "$(($(date +%s) - t0)) s: step $(steps), load $(cut -d' ' -f1 /proc/loadavg)"
done
last=$(steps)
awk -v a="$released" -v b="$last" -v s="$(($(date +%s) - at))" \
  'BEGIN { printf "after the release: %d steps in %d s, %.2f steps a second\n", b - a, s, (b - a) / s }'
