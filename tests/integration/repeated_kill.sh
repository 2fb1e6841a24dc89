#!/usr/bin/env bash
# kill -9 zone0's edge agent KILLS times in a distributed run, over the default transport (UDP on
# loopback) or, with PROFILE=shm_only.xml, over Fast DDS's shared-memory transport only (nothing to
# fall back on). After every restart the
# agent must answer the state the simulator says again before the simulator gives the step up
# (its set-point timeout, a counted miss): the run ends with no miss, every kill restarted, and
# the books complete. Prints, per kill, the seconds from the restart to the first answer, and over
# shared memory how many segments dead processes left in /dev/shm (`fastdds shm clean` removes
# them, and only those whose owner is gone).
#   repeated_kill.sh SIM DATA OUT DOMAIN [KILLS=3] [PROFILE: default | a Fast DDS XML file]
set -euo pipefail
SIM=$1 DATA=$2 OUT=$3 DOMAIN=$4 KILLS=${5:-3}
HERE=$(cd "$(dirname "$0")" && pwd)
PROFILE=${6:-default}
source "$HERE/books.sh"
[ -w /dev/shm ] || { echo "skipped: no writable /dev/shm"; exit 77; }
rm -rf "$OUT" && mkdir -p "$OUT"
[ "$PROFILE" = default ] || export FASTRTPS_DEFAULT_PROFILES_FILE=$PROFILE
"$SIM" run --building "$DATA/buildings/athens_office.toml" \
  --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw" --season summer --controller nfq --zones 2 --days 12 --seed 2 \
  --json "$OUT/run.json" --distributed --domain "$DOMAIN" --state-dir "$OUT/state" 2> "$OUT/sim.log" &
sim=$!
trap 'kill $sim 2> /dev/null || true' EXIT
answers() { sqlite3 -cmd ".timeout 2000" "$OUT/state/zone0/book.sqlite" "SELECT COUNT(*) FROM answers" 2> /dev/null || echo 0; }
agent() { pgrep -f "plugtherm-edge --zone zone0 --domain $DOMAIN " || true; }
running() { kill -0 $sim 2> /dev/null; }
# Waits until cond holds, false if the run ends first.
until_() { while ! "$@"; do running || return 1; sleep 0.02; done; }
answered_beyond() { (($(answers) > $1)); }
restarted() { p=$(agent); [ -n "$p" ] && [ "$p" != "$1" ]; }
status=0
for k in $(seq 1 "$KILLS"); do
  until_ answered_beyond $((k * 150)) || { echo "the run ended before kill $k"; status=1; break; }
  old=$(agent)
  kill -9 "$old"
  n=$(answers)
  until_ restarted "$old" || { echo "zone0 was not restarted after kill $k"; status=1; break; }
  t=$(date +%s.%N)
  until_ answered_beyond "$n" || { echo "the restarted zone0 never answered (kill $k)"; status=1; break; }
  awk -v t="$t" -v now="$(date +%s.%N)" -v k="$k" 'BEGIN { printf "kill %d: first answer %.2f s after the restart\n", k, now - t }'
done
rc=0
wait $sim || rc=$?
trap - EXIT
[ $rc -eq 0 ] || { echo "the run failed ($rc)"; tail -5 "$OUT/sim.log"; exit 1; }
misses=$(jq .setpoint_misses "$OUT/run.json")
restarts=$(jq .restarts "$OUT/run.json")
echo "misses $misses, restarts $restarts"
[ "$misses" = 0 ] || { echo "$misses set-points missed: a restarted agent heard nothing before the step's timeout"; status=1; }
[ "$restarts" = "$KILLS" ] || { echo "$restarts restarts for $KILLS kills"; status=1; }
books_complete "$OUT/state" 1000 zone0 zone1 || status=1
if [ "$PROFILE" != default ] && command -v fastdds > /dev/null; then
  echo "left in /dev/shm by dead processes: $(fastdds shm clean 2>&1 | grep -i zombie | tr '\n' ' ')"
fi
exit $status
