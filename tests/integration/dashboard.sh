#!/usr/bin/env bash
# plugtherm-dash against a live distributed simulation on loopback:
#   echo --once --json returns the asked zone's sample; watch under tmux shows every zone and
#   quits on q; book reports a gap made on purpose; bad input is refused by name.
#   dashboard.sh SIM DASH DATA OUT DOMAIN
set -euo pipefail
SIM=$1 DASH=$2 DATA=$3 OUT=$4 DOMAIN=$5
rm -rf "$OUT" && mkdir -p "$OUT"
"$SIM" run --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw" \
  --season summer --controller nfq --zones 3 --days 92 --json "$OUT/run.json" \
  --distributed --domain "$DOMAIN" --state-dir "$OUT/state" 2> "$OUT/sim.log" &
sim=$!
session="plugtherm-dash-$DOMAIN"
cleanup() { tmux kill-session -t "$session" 2>/dev/null || true; kill "$sim" 2>/dev/null || true; wait "$sim" 2>/dev/null || true; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# echo: the right zone's sample, as one JSON object.
line=$("$DASH" --domain "$DOMAIN" echo agent_status --zone zone2 --once --json --timeout 30)
echo "echo: $line"
[[ $line == *'"zone_id":"zone2"'* ]] || fail "echo returned another zone's sample"
[[ $line == *'"model_version":'* ]] || fail "echo lacks model_version"
line=$("$DASH" --domain "$DOMAIN" echo setpoint --zone zone1 --once --csv --timeout 30 | tail -1)
[[ $line == *zone1* ]] || fail "csv echo: $line"

# watch: every zone on one screen, quits on q.
tmux new-session -d -s "$session" -x 160 -y 40 "$DASH --domain $DOMAIN watch"
# Discovery of every agent can take seconds when the machine is busy: wait up to 20 s.
for _ in $(seq 20); do
  sleep 1
  tmux capture-pane -t "$session" -p > "$OUT/watch.txt"
  grep -q "^zone0 " "$OUT/watch.txt" && grep -q "^zone1 " "$OUT/watch.txt" && grep -q "^zone2 " "$OUT/watch.txt" && break
done
cat "$OUT/watch.txt" | head -8
for zone in zone0 zone1 zone2; do grep -q "^$zone " "$OUT/watch.txt" || fail "watch does not show $zone"; done
grep -q "3 zones" "$OUT/watch.txt" || fail "watch header does not count 3 zones"
tmux resize-window -t "$session" -x 120 -y 20 2>/dev/null || tmux refresh-client -t "$session" 2>/dev/null || true
sleep 1
tmux capture-pane -t "$session" -p > "$OUT/watch_resized.txt"
tmux has-session -t "$session" 2>/dev/null || fail "watch died on a resize"
for zone in zone0 zone1 zone2; do grep -q "^$zone " "$OUT/watch_resized.txt" || fail "after a resize watch does not show $zone"; done
tmux send-keys -t "$session" q
sleep 1
tmux has-session -t "$session" 2>/dev/null && fail "watch did not quit on q"

# piped, watch prints plain lines.
# Given time for discovery on a busy machine (it has taken over 2.5 s under ctest -j2).
"$DASH" --domain "$DOMAIN" watch --timeout 8 > "$OUT/watch_plain.txt"
grep -q "^zone0 " "$OUT/watch_plain.txt" || fail "piped watch printed no rows"

# watch tells a frozen agent: zone1's row says gone within the loopback discovery lease (20 s)
# of a SIGSTOP, zone0's stays alive, and zone1 is alive again after SIGCONT.
agent1=$(pgrep -f -- "plugtherm-edge --zone zone1 --domain $DOMAIN ")
[ -n "$agent1" ] || fail "no zone1 agent to freeze"
"$DASH" --domain "$DOMAIN" watch --timeout 45 > "$OUT/watch_frozen.txt" &
watcher=$!
sleep 6
kill -STOP "$agent1"
sleep 28
kill -CONT "$agent1"
wait "$watcher"
grep -q "^zone1 .* alive$" "$OUT/watch_frozen.txt" || fail "watch never showed zone1's agent alive"
grep -q "^zone1 .* gone$" "$OUT/watch_frozen.txt" || fail "watch did not show zone1's frozen agent gone"
grep "^zone1 " "$OUT/watch_frozen.txt" | tail -1 | grep -q " alive$" || fail "zone1's agent not alive again after SIGCONT"
grep -q "^zone0 .* gone$" "$OUT/watch_frozen.txt" && fail "zone0's running agent was shown gone"

# book: a gap made on purpose is reported.
sqlite3 "$OUT/state/zone0/book.sqlite" ".backup $OUT/gappy.sqlite"  # a WAL book: copy through SQLite
sqlite3 "$OUT/gappy.sqlite" "DELETE FROM transitions WHERE seq BETWEEN 5 AND 7"
report=$("$DASH" book "$OUT/gappy.sqlite" --json)
echo "book: $report"
[[ $report == *'"gaps":[[5,7]]'* ]] || fail "book did not report the gap 5..7"
"$DASH" book "$OUT/gappy.sqlite" | grep -q "gaps: 5..7" || fail "readable book output lacks the gap"

# errors name what is wrong and exit non-zero.
if "$DASH" --domain "$DOMAIN" echo no_such_topic --once 2> "$OUT/err.txt"; then fail "unknown topic accepted"; fi
grep -q "unknown topic 'no_such_topic'" "$OUT/err.txt" || fail "error does not name the topic"
if "$DASH" book /no/such/book.sqlite 2> "$OUT/err.txt"; then fail "missing book accepted"; fi
grep -q "/no/such/book.sqlite" "$OUT/err.txt" || fail "error does not name the file"
echo "dashboard: all checks passed"
