#!/usr/bin/env bash
# Cyclone DDS 0.10 against live plugtherm processes (tests/interop/cyclone_probe.c), configured
# by deploy/dds/cyclonedds.xml as shipped; plugtherm runs with no profile (its loopback default).
#   interop.sh MODE DOMAIN OUT PROBE SRC EDGE TRAINER SIM DASH
#   edge:    a plugtherm-edge with Cyclone as its house and trainer; two plugtherm-dash echo
#            readers (one filtered to the agent's zone) of the states Cyclone writes for two zones.
#   trainer: a plugtherm-trainer with Cyclone as the agent of two zones.
#   house:   a 12-zone distributed plugtherm-sim run with Cyclone listening to its states and answers.
# Exits 77 (skipped) with the reason when the probe was not built (no Cyclone DDS).
set -euo pipefail
MODE=$1 DOMAIN=$2 OUT=$3 PROBE=$4 SRC=$5 EDGE=$6 TRAINER=$7 SIM=$8 DASH=$9
if [[ -z $PROBE || ! -x $PROBE ]]; then
  echo "interop: SKIPPED: Cyclone DDS was not found when configuring (install cyclonedds-dev and cyclonedds-tools, as scripts/setup.sh does, and configure again)"
  exit 77
fi
export CYCLONEDDS_URI="file://$SRC/deploy/dds/cyclonedds.xml"
rm -rf "$OUT" && mkdir -p "$OUT"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$OUT"/*.log; do echo "== $f"; tail -20 "$f"; done; exit 1; }

case $MODE in
  edge)
    "$EDGE" --zone cy-a --domain "$DOMAIN" --state-dir "$OUT/edge" --lockstep --trainer remote --remote-timeout 5 \
      2> "$OUT/edge.log" & pids+=($!)
    "$DASH" --domain "$DOMAIN" echo zone_state --zone cy-a --json > "$OUT/filtered.jsonl" 2> "$OUT/dash_filtered.log" & pids+=($!)
    "$DASH" --domain "$DOMAIN" echo zone_state --json > "$OUT/all.jsonl" 2> "$OUT/dash_all.log" & pids+=($!)
    # 3 readers of zone_state: the agent and both echoes, matched before Cyclone writes its first state.
    "$PROBE" edge "$DOMAIN" cy-a cy-b 3 > "$OUT/probe.log" 2>&1 || fail "the Cyclone probe"
    cat "$OUT/probe.log"
    # The agent's content-filtered reader (zone_id = 'cy-a') is what plugtherm-dash --zone uses:
    # Cyclone does not filter at the writer, so this is Fast DDS filtering another vendor's samples.
    [[ -s $OUT/filtered.jsonl ]] || fail "the filtered plugtherm-dash echo received nothing"
    grep -q '"zone_id":"cy-b"' "$OUT/filtered.jsonl" && fail "the reader filtered to cy-a received cy-b's states"
    grep -q '"zone_id":"cy-a"' "$OUT/filtered.jsonl" || fail "the filtered reader lacks cy-a's states"
    grep -q '"zone_id":"cy-b"' "$OUT/all.jsonl" || fail "the unfiltered reader lacks cy-b's states"
    grep -q '"zone_id":"cy-a"' "$OUT/all.jsonl" || fail "the unfiltered reader lacks cy-a's states"
    echo "interop: filtered echo $(wc -l < "$OUT/filtered.jsonl") states of cy-a only; unfiltered $(wc -l < "$OUT/all.jsonl") of both zones"
    ;;
  trainer)
    # nfq-paper's network: 4 readings in, 2 x 10 hidden, one output per action (controller_config.h).
    "$TRAINER" --domain "$DOMAIN" --state-dir "$OUT/trainer" --controller nfq-paper 2> "$OUT/trainer.log" & pids+=($!)
    "$PROBE" trainer "$DOMAIN" cy-t cy-u 4,10,10,3 > "$OUT/probe.log" 2>&1 || fail "the Cyclone probe"
    cat "$OUT/probe.log"
    ;;
  house)
    # 12 zones: 14 Fast DDS participants hold indexes 0..13, beyond Cyclone's default
    # MaxAutoParticipantIndex (9), which cyclonedds.xml raises.
    zones=()
    for z in $(seq 0 11); do zones+=("zone$z"); done
    "$SIM" run --building "$SRC/zone_sim/data/buildings/athens_office.toml" \
      --weather "$SRC/zone_sim/data/weather/GRC_Athens.167160_IWEC.epw" --season summer --controller nfq --zones 12 \
      --days 2 --json "$OUT/run.json" --distributed --domain "$DOMAIN" --state-dir "$OUT/state" 2> "$OUT/sim.log" &
    sim=$!
    pids+=($sim)
    # Started once the run's participants hold their indexes, as a tool joining a running house.
    for _ in $(seq 100); do [[ -e $OUT/state/zone11/book.sqlite ]] && break; sleep 0.1; done
    sleep 1
    "$PROBE" house "$DOMAIN" 120 "${zones[@]}" > "$OUT/probe.log" 2>&1 || fail "the Cyclone probe"
    cat "$OUT/probe.log"
    wait "$sim" || fail "the distributed run beside the Cyclone reader"
    ;;
  *) echo "interop.sh: unknown mode $MODE"; exit 2 ;;
esac
echo "interop $MODE: all checks passed"
