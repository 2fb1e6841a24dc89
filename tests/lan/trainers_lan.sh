#!/usr/bin/env bash
# Several trainers on a LAN of network namespaces (trainer_service/zone_assignment.h): a
# --distributed run of LAN_ZONES zones (64) with --trainers 3, every process on a host of its own
# (house: the simulator; trainer0..2; zone0..N-1: one edge agent each), a deploy/dds profile on each.
#   trainers_lan.sh SIM DATA OUT DOMAIN [PROFILE]
#     PROFILE: lan (deploy/dds/lan.xml, multicast discovery) or discovery_client
#              (deploy/dds/discovery_client.xml, through `fastdds discovery` on the house's host)
# The run starts on Friday 1 January and lasts 4 days; every agent retrains at its first step of
# each day after the first (06:00, when the office's day begins), so an agent's model version v
# is day v's, trained at step 144 v + 36. After Saturday's (step 190) trainer1's host leaves the
# LAN and its process is killed: the simulator restarts it, but on a dead link (a machine that is
# down). Once both survivors have noticed, Sunday's retrains are theirs to answer. After Sunday's
# (step 340) the host comes back and trainer1 is killed again (Fast DDS 2.9 never takes up an
# interface that was down when its participant started), so it restarts on the LAN and takes its
# zones back for Monday.
# Checks:
#   - no set-point missed, and the KPIs equal the in-process run's (wall times aside);
#   - each zone's first model came from one trainer, and every trainer served zones;
#   - both survivors name the group without trainer1 within 40 s (a trainer's lease is 10 s in
#     lan.xml and in discovery_super_client.xml), and
#     each of trainer1's zones got every model from then on from one survivor;
#   - both survivors name the group of three again within 40 s of trainer1's return, and each of
#     its zones got every model from then on from trainer1;
#   - the zones of trainer0 and trainer2 never moved: their every model came from their trainer;
#   - per zone, the book of the trainer that serves it at the end holds exactly the agent's
#     transitions: 0 lost, 0 not the agent's, 0 duplicated (for trainer1's zones, what it missed
#     while it was away came back in the agents' resends).
# trainer1's return used to stall the run (from 2 steps a second to under 0.2: every agent's
# receive thread in Fast DDS 2.9's StatefulReader::processGapMsg on its then transient-local
# BookWatermark reader); the watermarks are volatile and repeated now (core/dds/topics.h).
# Prints the split and the takeover time. Exit 77 (skipped) without root or network namespaces.
set -euo pipefail
SIM=$1 DATA=$2 OUT=$3 DOMAIN=$4 PROFILE=${5:-lan}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
. "$SRC/tests/lan/lan_hosts.sh"
ZONES=${LAN_ZONES:-64} DAYS=4 DAY=144 RETRAIN_AT=36 CUT_AT=190 BACK_AT=340

[ "$(id -u)" = 0 ] || { echo "skipped: network namespaces need root"; exit 77; }
command -v ip > /dev/null || { echo "skipped: no ip (iproute2)"; exit 77; }
P=pt$DOMAIN-$$-
ip netns add "${P}probe" 2> /dev/null || { echo "skipped: ip netns add fails here"; exit 77; }
ip netns del "${P}probe"

HOSTS=(house trainer0 trainer1 trainer2)
for ((i = 0; i < ZONES; i++)); do HOSTS+=("zone$i"); done
declare -A ADDR
for i in "${!HOSTS[@]}"; do ADDR[${HOSTS[i]}]=10.78.$((DOMAIN % 250)).$((i + 2)); done
sim_pid=
teardown() {
  [ -n "$sim_pid" ] && kill "$sim_pid" 2> /dev/null && wait "$sim_pid" 2> /dev/null || true
  lan_hosts_down "$P" "${HOSTS[@]}"
}
trap teardown EXIT
trap 'exit 143' TERM INT

rm -rf "$OUT" && mkdir -p "$OUT/profiles"
lan_hosts_up "$P" "${HOSTS[@]}"
for h in "${HOSTS[@]}"; do
  case $PROFILE in
    lan) sed "s/192\.0\.2\.10/${ADDR[$h]}/" "$SRC/deploy/dds/lan.xml" > "$OUT/profiles/$h.xml" ;;
    discovery_client)  # the trainers as super clients (deploy/dds/discovery_super_client.xml says why)
      file=discovery_client.xml
      [[ $h == trainer* ]] && file=discovery_super_client.xml
      sed "s/192\.0\.2\.1\b/${ADDR[house]}/" "$SRC/deploy/dds/$file" > "$OUT/profiles/$h.xml" ;;
    *) echo "trainers_lan: PROFILE must be lan or discovery_client, not $PROFILE"; exit 2 ;;
  esac
done

# Every host knows every other's MAC address: the kernel keeps one neighbour table for all its
# namespaces and refuses entries past net.ipv4.neigh.default.gc_thresh3 (1024), which 68 hosts
# learning each other by ARP pass ("neighbor table overflow": half of the agents never matched).
# Permanent entries do not count, and on a real LAN each host has a kernel of its own anyway.
declare -A MAC
for h in "${HOSTS[@]}"; do MAC[$h]=$(ip -n "$P$h" -br link show eth0 | awk '{print $3}'); done
for h in "${HOSTS[@]}"; do
  for o in "${HOSTS[@]}"; do
    [ "$o" = "$h" ] || echo "neigh add ${ADDR[$o]} lladdr ${MAC[$o]} dev eth0 nud permanent"
  done | ip -n "$P$h" -batch -
done

# The discovery server runs beside the simulator: the host that stays up (on a real LAN, the
# gateway), so the trainers' comings and goings are what it sees.
if [ "$PROFILE" = discovery_client ]; then
  command -v fastdds > /dev/null || { echo "skipped: no fastdds (the discovery server's tool)"; exit 77; }
  ip netns exec "${P}house" fastdds discovery -i 0 -l "${ADDR[house]}" -p 11811 > "$OUT/discovery-server.log" 2>&1 &
fi

q() { sqlite3 -cmd ".timeout 2000" "$1" "$2" 2> /dev/null || true; }
state=$OUT/run
step_now() { q "$state/zone0/book.sqlite" "SELECT COALESCE(MAX(step) - MIN(step), -1) FROM answers"; }
wait_step() {
  while kill -0 "$sim_pid" 2> /dev/null; do
    s=$(step_now)
    [ -n "$s" ] && ((s >= $1)) && return 0
    sleep 0.1
  done
  return 1
}
now() { date +%s.%N; }
elapsed() { awk -v a="$(now)" -v b="$1" 'BEGIN { printf "%.1f", a - b }'; }
# groups_named TRAINER GROUP: how often TRAINER's log said it saw exactly GROUP ("trainer0 trainer2").
groups_named() { grep -c "^plugtherm-trainer: trainers $2: " "$state/$1.log" || true; }
# wait_group TRAINER GROUP COUNT LIMIT_S: until TRAINER named GROUP COUNT times; prints the seconds.
wait_group() {
  local t0
  t0=$(now)
  while (($(groups_named "$1" "$2") < $3)); do
    awk -v e="$(elapsed "$t0")" -v m="$4" 'BEGIN { exit !(e > m) }' && { echo "none"; return; }
    sleep 0.1
  done
  elapsed "$t0"
}
# The trainers whose registry holds version $2 of zone $1's model (none: the agent trained it).
served_by() {
  local t who=
  for t in trainer0 trainer1 trainer2; do
    [ -n "$(q "$state/$t/models.sqlite" "SELECT 1 FROM models WHERE zone_id = '$1' AND version = $2")" ] && who+="$t "
  done
  echo "${who% }"
}
# The model version of the first retrain after step $1.
version_after() { echo $((($1 - RETRAIN_AT) / DAY + 1)); }
trainer1_pids() { ip netns pids "${P}trainer1" | xargs -r; }

run_args=(run --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw"
  --season winter --controller nfq --zones "$ZONES" --days "$DAYS" --seed 5)
prefix="ip netns exec $P{child} env FASTRTPS_DEFAULT_PROFILES_FILE=$OUT/profiles/{child}.xml"
start=$(now)
ip netns exec "${P}house" env FASTRTPS_DEFAULT_PROFILES_FILE="$OUT/profiles/house.xml" "$SIM" "${run_args[@]}" \
  --json "$OUT/run.json" --distributed --trainers 3 --domain "$DOMAIN" --state-dir "$state" --child-prefix "$prefix" \
  2> "$OUT/run.log" &
sim_pid=$!
echo "netns LAN with 3 trainers ($PROFILE): $ZONES zones, $DAYS days"

# The run's own words, when it stops before the script is done with it.
run_failed() { echo "$1"; tail -20 "$OUT/run.log"; tail -n 3 "$state"/trainer*.log; exit 1; }
status=0
# switch_trainer1 STEP up|down GROUP WHAT: at STEP trainer1's link goes up or down and its process
# is killed (the simulator restarts it); waits until both survivors name GROUP and sets
# `noticed` to the step by then.
switch_trainer1() {
  local n0 n2 t0 t2
  wait_step "$1" || run_failed "the run ended before step $1"
  n0=$(groups_named trainer0 "$3") n2=$(groups_named trainer2 "$3")
  ip -n "${P}trainer1" link set eth0 "$2"
  kill -9 $(trainer1_pids) 2> /dev/null || true
  echo "trainer1 $4 at step $(step_now)"
  t0=$(wait_group trainer0 "$3" $((n0 + 1)) 40)
  t2=$(wait_group trainer2 "$3" $((n2 + 1)) 40)
  noticed=$(step_now)
  [ -n "$noticed" ] || run_failed "zone0's book could not be read"
  echo "the survivors named $3 within $t0 s (trainer0) and $t2 s more (trainer2), by step $noticed"
  [ "$t0" != none ] && [ "$t2" != none ] || status=1
}
switch_trainer1 "$CUT_AT" down "trainer0 trainer2" "off the LAN and killed"
taken=$(version_after "$noticed")  # the first model version the survivors answer for trainer1's zones
# Killed again on a live link: Fast DDS 2.9 never takes up an interface that was down when its
# participant started.
switch_trainer1 "$BACK_AT" up "trainer0 trainer1 trainer2" "back on the LAN and restarted"
back=$(version_after "$noticed")  # the first model version trainer1 answers again

rc=0
wait "$sim_pid" || rc=$?
sim_pid=
wall=$(elapsed "$start")
[ $rc -eq 0 ] || run_failed "the run failed ($rc)"
misses=$(jq .setpoint_misses "$OUT/run.json")
[ "$misses" = 0 ] || { echo "$misses set-points missed"; status=1; }

"$SIM" "${run_args[@]}" --json "$OUT/in_process.json" 2> "$OUT/in_process.log" ||
  { echo "the in-process run failed:"; tail -5 "$OUT/in_process.log"; exit 1; }
same='del(.wall_seconds, .distributed, .restarts, .setpoint_misses, .threads)'
if ! diff <(jq -S "$same" "$OUT/run.json") <(jq -S "$same" "$OUT/in_process.json") > "$OUT/kpi.diff"; then
  echo "the KPIs differ from the in-process run's ($OUT/kpi.diff)"
  status=1
fi

cols="seq, step_time, outdoor_c, solar_w_m2, indoor_rh_pct, indoor_c, action, next_outdoor_c, next_solar_w_m2,"
cols+=" next_indoor_rh_pct, next_indoor_c, energy_kwh, pmv, next_pmv, terminal, setpoint_c"
declare -A split
moved=0 returned=0 lost_total=0
for ((i = 0; i < ZONES; i++)); do
  z=zone$i t=$(served_by "zone$i" 1)
  [[ $t =~ ^trainer[0-2]$ ]] || { echo "$z: its first model came from '$t', not from one trainer"; status=1; continue; }
  split[$t]=$((${split[$t]:-0} + 1))
  versions=$(q "$state/$z/models.sqlite" "SELECT MAX(version) FROM models WHERE zone_id = '$z'") owner=$t
  ((versions == DAYS - 1)) || { echo "$z: $versions models, not one a day after the first"; status=1; }
  for ((v = 2; v <= versions; v++)); do
    by=$(served_by "$z" "$v") want=$t
    if [ "$t" = trainer1 ] && ((v >= back)); then
      [ "$by" = trainer1 ] || { echo "$z: model $v came from '$by', not from trainer1 after its return"; status=1; }
      ((v == back)) && returned=$((returned + 1)) owner=trainer1
      continue
    fi
    if [ "$t" = trainer1 ] && ((v >= taken)); then
      [[ $by =~ ^trainer[02]$ ]] || { echo "$z: model $v came from '$by', not from one survivor"; status=1; }
      ((v == taken)) && moved=$((moved + 1)) owner=$by
      continue
    fi
    [ "$t" = trainer1 ] && continue  # between the cut and its notice: local, or trainer1's
    [ "$by" = "$want" ] || { echo "$z: model $v came from '$by', not from $want"; status=1; }
  done
  q "$state/$z/book.sqlite" "SELECT $cols FROM transitions WHERE zone_id = '$z' ORDER BY seq" > "$OUT/$z.agent.rows"
  [[ $owner =~ ^trainer[0-2]$ ]] || owner=$t
  q "$state/$owner/book.sqlite" "SELECT $cols FROM transitions WHERE zone_id = '$z' ORDER BY seq" > "$OUT/$z.trainer.rows"
  n=$(wc -l < "$OUT/$z.agent.rows")
  lost=$(comm -23 <(sort "$OUT/$z.agent.rows") <(sort "$OUT/$z.trainer.rows") | wc -l)
  extra=$(comm -13 <(sort "$OUT/$z.agent.rows") <(sort "$OUT/$z.trainer.rows") | wc -l)
  dup=$(q "$state/$owner/book.sqlite" "SELECT COUNT(*) - COUNT(DISTINCT seq) FROM transitions WHERE zone_id = '$z'")
  if ((n == 0 || lost != 0 || extra != 0 || dup != 0)); then
    echo "$z: $n transitions, $owner's book: $lost lost, $extra not the agent's, $dup duplicated"
    status=1
  fi
  lost_total=$((lost_total + lost))
done
echo "first models by trainer: trainer0 ${split[trainer0]:-0}, trainer1 ${split[trainer1]:-0}, trainer2 ${split[trainer2]:-0}"
for t in trainer0 trainer1 trainer2; do ((${split[$t]:-0} > 0)) || { echo "$t served no zone"; status=1; }; done
((moved > 0)) || { echo "no zone's model moved to a survivor"; status=1; }
((taken <= DAYS - 1)) || { echo "the survivors noticed after the last retrain"; status=1; }
((returned > 0)) || { echo "no zone's model came back to trainer1"; status=1; }
((back <= DAYS - 1)) || { echo "trainer1 came back after the last retrain"; status=1; }
fallbacks=0
for ((i = 0; i < ZONES; i++)); do
  z=zone$i
  f=$(q "$state/$z/book.sqlite" "SELECT state FROM resume_state" | awk '$1 == "agent.remote_fallbacks" {n = $2} END {print n + 0}')
  fallbacks=$((fallbacks + f))
done
echo "books of $ZONES zones checked against their trainer's: $lost_total transitions lost; $moved zones moved to" \
  "the survivors from model $taken on and $returned back to trainer1 from model $back on; local fallbacks $fallbacks"
echo "netns LAN with 3 trainers ($PROFILE): wall ${wall} s, misses $misses, status $status"
[ $status -eq 0 ] || tail -n 3 "$state"/trainer*.log
exit $status
