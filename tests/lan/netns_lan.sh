#!/usr/bin/env bash
# A small LAN of network namespaces and a distributed run on it, with one network fault.
#   netns_lan.sh SIM DATA OUT DOMAIN PROFILE FAULT
#     PROFILE: lan (deploy/dds/lan.xml, multicast discovery on one interface) or discovery_client
#              (deploy/dds/discovery_client.xml, through `fastdds discovery` on the gateway)
#     FAULT:   none | partition (the gateway cut off for a simulated day) | flap (zone1's link
#              down FLAP_DOWN s every FLAP_PERIOD s of wall time; the simulator cannot reach it
#              either, so the lockstep waits) | flap-trainer (the same rhythm, only zone1's path to
#              the gateway cut, by nftables: zone1 goes on controlling) | trainer-restart (kill -9, book
#              intact) | trainer-wipe (kill -9 and its book deleted) | loss (30 % of the packets
#              every host receives dropped by nftables) | delay (every packet a host sends on eth0
#              held LAN_DELAY_MS: each path between two hosts delayed once, a round trip twice) |
#              jitter (held 150 ms + uniform [0, 100] ms, 200 +- 50 ms a path: packets sent less than
#              100 ms apart to one host may swap) | reorder (100 ms + uniform [0, 200] ms: packets of
#              a burst arrive in a shuffled order; the queue must count some overtaken) |
#              delay-partition (the gateway cut off as in partition on a link whose packets are held
#              100 ms: from Sunday 18:00, plus the steps the undelayed run goes on while the rules go
#              in, until the agents have remote retrains again; the cut from Monday 2:00 or an hour
#              after the delay came on, for a simulated day, so that it holds Monday's first retrain)
#     The delayed faults hold packets in plugtherm-delay-queue (tests/lan/delay_queue.cc, path in
#     LAN_DELAY_QUEUE) on NFQUEUE, fed by an iptables rule (the nft queue statement needs
#     CONFIG_NFT_QUEUE, which this VM's kernel lacks); without it, tc netem where the kernel has
#     sch_netem (not reorder: only the queue counts what was reordered). As the delay comes on
#     (before the run; for delay-partition on Sunday) a probe
#     measures zone0's round trip to the gateway (a TCP SYN to a closed port and its RST, 5 times)
#     and fails unless it lies in [2 x delay, 2 x (delay + jitter) + 100 ms]: a delay that
#     silently did nothing fails. The rule has no queue bypass and the queue no fail-open, so a
#     dead or overrun queue drops packets (the run stalls or fails) instead of sending them on
#     undelayed; each queue must also be alive at the end and have released packets.
# Hosts: <p>lan holds the bridge; <p>trainer (the gateway) the trainer (and the discovery server), <p>house the
# simulator (it stands for the house and the Pis' sensors), <p>zone0/1 one edge agent each. Every
# address is inside these namespaces. The simulator starts its children in their hosts with
# --child-prefix 'ip netns exec <p>{child} env FASTRTPS_DEFAULT_PROFILES_FILE=...', each with the
# profile as a user installs it (the shipped file with that host's address put in).
# Checks: the run ends with no missed set-point; per zone the trainer's book holds exactly the
# agent's transitions (0 lost, 0 duplicated, equal rows); after the fault heals the agents get
# remote retrains again (remote_answered rises). Prints the resynchronisation times.
# Exit 77 (skipped) when not root or network namespaces are not available, or a delayed fault has
# no way to delay here.
# Tunables: LAN_DAYS (6), FLAP_DOWN (12: beyond lan.xml's 10 s lease), FLAP_PERIOD (30), LAN_LOSS_PCT (30),
# LAN_CUT_MIN_S (0: the partition lasts a simulated day and at least this many seconds of wall time,
# e.g. beyond the participants' lease, so that each side forgets the other), LAN_DELAY_MS and
# LAN_JITTER_MS (the fault's, above), LAN_DELAY_SEED (1; host i's queue draws with seed + i).
set -euo pipefail
SIM=$1 DATA=$2 OUT=$3 DOMAIN=$4 PROFILE=$5 FAULT=$6
SRC=$(cd "$(dirname "$0")/../.." && pwd)
. "$SRC/tests/lan/lan_hosts.sh"
DAYS=${LAN_DAYS:-6} FLAP_DOWN=${FLAP_DOWN:-12} FLAP_PERIOD=${FLAP_PERIOD:-30} LOSS=${LAN_LOSS_PCT:-30}
CUT_MIN_S=${LAN_CUT_MIN_S:-0}
case $FAULT in
  delay) DELAY_MS=${LAN_DELAY_MS:-200} JITTER_MS=${LAN_JITTER_MS:-0} ;;
  delay-partition) DELAY_MS=${LAN_DELAY_MS:-100} JITTER_MS=${LAN_JITTER_MS:-0} ;;
  jitter) DELAY_MS=${LAN_DELAY_MS:-150} JITTER_MS=${LAN_JITTER_MS:-100} ;;
  reorder) DELAY_MS=${LAN_DELAY_MS:-100} JITTER_MS=${LAN_JITTER_MS:-200} ;;
  *) DELAY_MS=0 JITTER_MS=0 ;;
esac
STEPS_PER_DAY=144  # 10-minute steps
# Faults begin at noon of day 3, Monday 4 January 2021 (the season begins on a Friday and the
# office is empty at the weekend), so that the cut holds occupied hours and a nightly retrain.
FAULT_AT=$((3 * STEPS_PER_DAY + STEPS_PER_DAY / 2))

[ "$(id -u)" = 0 ] || { echo "skipped: network namespaces need root"; exit 77; }
command -v ip > /dev/null || { echo "skipped: no ip (iproute2)"; exit 77; }
# The shell's pid is in every namespace's name: a namespace left by a run that was killed, or
# one of a second checkout's runs at the same time, must not stop this one.
P=pt$DOMAIN-$$-
ip netns add "${P}probe" 2> /dev/null || { echo "skipped: ip netns add fails here"; exit 77; }
delay_by=
if ((DELAY_MS + JITTER_MS > 0)); then
  if [ -n "${LAN_DELAY_QUEUE:-}" ] && command -v iptables > /dev/null; then
    [ -x "$LAN_DELAY_QUEUE" ] || { ip netns del "${P}probe"; echo "netns_lan: LAN_DELAY_QUEUE=$LAN_DELAY_QUEUE is not a program"; exit 2; }
    delay_by=queue
  elif [ "$FAULT" != reorder ] && ip netns exec "${P}probe" tc qdisc add dev lo root netem delay 1ms 2> /dev/null; then
    delay_by=netem
  else
    ip netns del "${P}probe"
    # Debian 12's kernel has netem as a module (sch_netem.ko); this VM's kernel has neither it
    # nor module loading, but has NFQUEUE's iptables target.
    echo "skipped: no way to delay packets here: plugtherm-delay-queue (LAN_DELAY_QUEUE='${LAN_DELAY_QUEUE:-}'; needs" \
      "libnetfilter-queue-dev at build time) with iptables ($(command -v iptables || echo missing)), or, but for" \
      "reorder, tc netem (not in this kernel, $(uname -r))"
    exit 77
  fi
fi
ip netns del "${P}probe"
if [ "$FAULT" = loss ] || [ "$FAULT" = flap-trainer ]; then
  command -v nft > /dev/null || { echo "skipped: the loss fault needs nft (Debian package nftables)"; exit 77; }
fi

HOSTS=(trainer house zone0 zone1)
declare -A ADDR=([trainer]=10.77.$((DOMAIN % 250)).1 [house]=10.77.$((DOMAIN % 250)).2 [zone0]=10.77.$((DOMAIN % 250)).10
  [zone1]=10.77.$((DOMAIN % 250)).11)
sim_pid= server_pid=
queue_pids=()
teardown() {
  for pid in "${queue_pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  [ -n "$sim_pid" ] && kill "$sim_pid" 2> /dev/null && wait "$sim_pid" 2> /dev/null || true
  [ -n "$server_pid" ] && kill "$server_pid" 2> /dev/null && wait "$server_pid" 2> /dev/null || true
  # Whatever still runs inside a namespace (the discovery server, a stray child) goes with it.
  lan_hosts_down "$P" "${HOSTS[@]}"
}
trap teardown EXIT
trap 'exit 143' TERM INT  # so that a run stopped by hand also leaves no namespace behind

rm -rf "$OUT" && mkdir -p "$OUT/profiles"
lan_hosts_up "$P" "${HOSTS[@]}"

# Each host's profile, as a user makes it from the shipped file (deploy/dds says what to replace).
for h in "${HOSTS[@]}"; do
  case $PROFILE in
    lan) sed "s/192\.0\.2\.10/${ADDR[$h]}/" "$SRC/deploy/dds/lan.xml" > "$OUT/profiles/$h.xml" ;;
    discovery_client) sed "s/192\.0\.2\.1\b/${ADDR[trainer]}/" "$SRC/deploy/dds/discovery_client.xml" > "$OUT/profiles/$h.xml" ;;
    *) echo "netns_lan: PROFILE must be lan or discovery_client, not $PROFILE"; exit 2 ;;
  esac
done
if [ "$PROFILE" = discovery_client ]; then
  ip netns exec "${P}trainer" fastdds discovery -i 0 -l "${ADDR[trainer]}" -p 11811 > "$OUT/discovery-server.log" 2>&1 &
  server_pid=$!
fi
if [ "$delay_by" = queue ]; then
  i=0
  for h in "${HOSTS[@]}"; do
    ip netns exec "$P$h" "$LAN_DELAY_QUEUE" --queue 0 --delay-ms "$DELAY_MS" --jitter-ms "$JITTER_MS" \
      --seed $((${LAN_DELAY_SEED:-1} + i)) > "$OUT/delay-queue-$h.log" 2>&1 &
    queue_pids+=($!)
    i=$((i + 1))
  done
  for h in "${HOSTS[@]}"; do
    for _ in $(seq 50); do grep -q '^ready' "$OUT/delay-queue-$h.log" || sleep 0.1; done
    grep -q '^ready' "$OUT/delay-queue-$h.log" || { echo "the delay queue on $h did not start:"; cat "$OUT/delay-queue-$h.log"; exit 1; }
  done
  head -1 "$OUT/delay-queue-zone0.log"
fi
# On each host's way out, so that every path between two hosts is delayed once; then the proof.
delay_on() {
  for h in "${HOSTS[@]}"; do
    if [ "$delay_by" = queue ]; then
      ip netns exec "$P$h" iptables -A OUTPUT -o eth0 -j NFQUEUE --queue-num 0
    else  # uniform in [DELAY_MS, DELAY_MS + JITTER_MS], as the queue draws
      ip netns exec "$P$h" tc qdisc add dev eth0 root netem delay "$((DELAY_MS * 1000 + JITTER_MS * 500))us" "$((JITTER_MS * 500))us"
    fi
  done
  # A SYN to the gateway's closed port 9 and the RST back cross both hosts' way out.
  local rtts lo=$((2 * DELAY_MS)) hi=$((2 * (DELAY_MS + JITTER_MS) + 100))
  rtts=$(ip netns exec "${P}zone0" bash -c 'for _ in 1 2 3 4 5; do
      t=$EPOCHREALTIME; timeout 5 bash -c ": 2> /dev/null 3<> /dev/tcp/$0/9"; u=$EPOCHREALTIME
      echo $(((${u/./} - ${t/./}) / 1000)); done' "${ADDR[trainer]}" | sort -n | tr '\n' ' ')
  echo "round trip zone0 -> gateway: $rtts ms (${delay_by}; want $lo..$hi)"
  for r in $rtts; do ((r >= lo && r <= hi)) || { echo "round trip $r ms outside $lo..$hi ms: the delay is not what was asked"; exit 1; }; done
}
delay_off() {
  for h in "${HOSTS[@]}"; do
    if [ "$delay_by" = queue ]; then
      ip netns exec "$P$h" iptables -D OUTPUT -o eth0 -j NFQUEUE --queue-num 0
    else
      ip netns exec "$P$h" tc qdisc del dev eth0 root
    fi
  done
}
# The delayed partition's link is slow only around the cut (below): the days before and after it
# would take minutes delayed, and tell nothing the delay fault does not.
[ -n "$delay_by" ] && [ "$FAULT" != delay-partition ] && delay_on
if [ "$FAULT" = loss ]; then
  for h in "${HOSTS[@]}"; do
    ip netns exec "$P$h" nft -f - << EOF
table inet lanloss {
  chain in {
    type filter hook input priority 0; policy accept;
    iifname "eth0" numgen random mod 100 < $LOSS counter drop
  }
}
EOF
  done
fi

q() { sqlite3 -cmd ".timeout 2000" "$1" "$2" 2> /dev/null || true; }
state=$OUT/run
step_now() { q "$state/zone0/book.sqlite" "SELECT COALESCE(MAX(step) - MIN(step), -1) FROM answers"; }  # since the run began
book_n() { # a wiped book holds nothing
  local n
  n=$(q "$1" "SELECT COUNT(*) FROM transitions WHERE zone_id = '$2'")
  echo "${n:-0}"
}
# The trainer's rows of zone $1 numbered 1..$2 (an agent numbers its transitions 1, 2, ...).
book_upto() {
  local n
  n=$(q "$state/trainer/book.sqlite" "SELECT COUNT(*) FROM transitions WHERE zone_id = '$1' AND seq <= $2")
  echo "${n:-0}"
}
remote_answered() {
  q "$state/$1/book.sqlite" "SELECT state FROM resume_state" | awk '$1 == "agent.remote_answered" {n = $2} END {print n + 0}'
}
# A dead delay queue drops every packet, so the lockstep would wait until ctest's timeout.
queues_alive() {
  local i
  for i in "${!queue_pids[@]}"; do
    kill -0 "${queue_pids[i]}" 2> /dev/null || { echo "the delay queue on ${HOSTS[i]} died at step $(step_now)"; exit 1; }
  done
}
wait_step() { # wait_step N: until zone0 answered step N (or the run ended)
  while kill -0 "$sim_pid" 2> /dev/null; do
    queues_alive
    s=$(step_now)
    [ -n "$s" ] && ((s >= $1)) && return 0
    sleep 0.05
  done
  return 1
}
now() { date +%s.%N; }
elapsed() { awk -v a="$(now)" -v b="$1" 'BEGIN { printf "%.1f", a - b }'; }
# After a heal: seconds until the trainer holds every transition the agents held at the heal (all
# of 1..n, not just as many),
# and until each agent has a remote retrain answered again.
measure_resync() {
  local t0=$1 label=$2
  declare -A want answered
  local backlog=''
  for z in zone0 zone1; do
    want[$z]=$(book_n "$state/$z/book.sqlite" "$z")
    answered[$z]=$(remote_answered "$z")
    backlog+=" $z $((want[$z] - $(book_n "$state/trainer/book.sqlite" "$z")))"
  done
  echo "transitions the trainer's book lacks at the heal:$backlog"
  local book_s='' remote_s='' waited=0
  while kill -0 "$sim_pid" 2> /dev/null && { [ -z "$book_s" ] || [ -z "$remote_s" ]; }; do
    queues_alive
    if [ -z "$book_s" ]; then
      ok=1
      for z in zone0 zone1; do (($(book_upto "$z" "${want[$z]}") == want[$z])) || ok=0; done
      ((ok)) && book_s=$(elapsed "$t0")
    fi
    if [ -z "$remote_s" ]; then
      ok=1
      for z in zone0 zone1; do (($(remote_answered "$z") > answered[$z])) || ok=0; done
      ((ok)) && remote_s=$(elapsed "$t0")
    fi
    sleep 0.05
  done
  echo "resync after $label: trainer's book complete ${book_s:-not before the run ended} s," \
    "remote retrains again ${remote_s:-not before the run ended} s"
  # A flap the run's end cut short proves nothing either way (the books are still checked).
  [[ $FAULT = flap* ]] && { [ -z "$book_s" ] || [ -z "$remote_s" ]; } && return 0
  echo "$label ${book_s:-none} ${remote_s:-none}" >> "$OUT/resync.txt"
}

prefix="ip netns exec $P{child} env FASTRTPS_DEFAULT_PROFILES_FILE=$OUT/profiles/{child}.xml"
: > "$OUT/resync.txt"
start=$(now)
ip netns exec "${P}house" env FASTRTPS_DEFAULT_PROFILES_FILE="$OUT/profiles/house.xml" \
  "$SIM" run --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw" \
  --season winter --controller nfq --zones 2 --days "$DAYS" --seed 3 --json "$OUT/run.json" \
  --distributed --domain "$DOMAIN" --state-dir "$state" --child-prefix "$prefix" 2> "$OUT/run.log" &
sim_pid=$!
echo "netns LAN ($PROFILE, fault $FAULT): ${DAYS} days, 2 zones, hosts ${ADDR[*]}"

# cut_pair A B add|delete: A and B drop what they receive from each other (nftables), the rest
# of the LAN (the simulator's path to both) untouched.
cut_pair() {
  for side in "$1 $2" "$2 $1"; do
    read -r me peer <<< "$side"
    if [ "$3" = add ]; then
      ip netns exec "$P$me" nft add table inet cut
      ip netns exec "$P$me" nft add chain inet cut in '{ type filter hook input priority 0; policy accept; }'
      ip netns exec "$P$me" nft add rule inet cut in ip saddr "${ADDR[$peer]}" drop
    else
      ip netns exec "$P$me" nft delete table inet cut
    fi
  done
}
trainer_pid() { ip netns pids "${P}trainer" | while read -r p; do
  grep -qa plugtherm-trainer "/proc/$p/cmdline" 2> /dev/null && echo "$p"; done; }
cut_growth=
case $FAULT in
  none) ;;
  partition | delay-partition)
    cut_at=$FAULT_AT
    if [ "$FAULT" = delay-partition ]; then
      wait_step $((3 * STEPS_PER_DAY - STEPS_PER_DAY / 4)) || true
      delay_on
      d=$(step_now)
      echo "delayed from step $d"
      cut_at=$((d + 6 > 3 * STEPS_PER_DAY + 12 ? d + 6 : 3 * STEPS_PER_DAY + 12))
    fi
    wait_step "$cut_at" || true
    ip -n "${P}trainer" link set eth0 down
    t=$(now) cut_step=$(step_now)
    echo "gateway cut off at step $cut_step"
    sleep 0.3  # what was already in the trainer's socket buffers
    before=$(book_n "$state/trainer/book.sqlite" zone0)
    wait_step $((cut_step + STEPS_PER_DAY)) || true
    while kill -0 "$sim_pid" 2> /dev/null && awk -v e="$(elapsed "$t")" -v m="$CUT_MIN_S" 'BEGIN { exit !(e < m) }'; do
      sleep 0.1
    done
    cut_growth=$(($(book_n "$state/trainer/book.sqlite" zone0) - before))
    ip -n "${P}trainer" link set eth0 up
    ip -n "${P}trainer" route add 224.0.0.0/4 dev eth0 2> /dev/null || true
    echo "gateway back at step $(step_now) after $(elapsed "$t") s; the trainer's book grew by $cut_growth meanwhile"
    measure_resync "$(now)" partition
    if [ "$FAULT" = delay-partition ]; then
      delay_off
      echo "delay off at step $(step_now)"
    fi
    ;;
  flap | flap-trainer)
    n=0
    wait_step "$STEPS_PER_DAY" || true  # the first after a day, however fast the run goes
    while kill -0 "$sim_pid" 2> /dev/null; do
      ((n == 0)) || sleep "$((FLAP_PERIOD - FLAP_DOWN))"
      kill -0 "$sim_pid" 2> /dev/null || break
      # Not in the second half: the run goes on while zone1 is cut off from the trainer, and one
      # that ends cut off leaves the last transitions in zone1's book only (the simulator's drain
      # at the end waits 15 s).
      (($(step_now) < DAYS * STEPS_PER_DAY / 2)) || break
      if [ "$FAULT" = flap ]; then
        ip -n "${P}zone1" link set eth0 down
      else
        cut_pair zone1 trainer add
      fi
      sleep "$FLAP_DOWN"
      if [ "$FAULT" = flap ]; then
        ip -n "${P}zone1" link set eth0 up
        ip -n "${P}zone1" route add 224.0.0.0/4 dev eth0 2> /dev/null || true
      else
        cut_pair zone1 trainer delete
      fi
      n=$((n + 1))
      echo "zone1 flap $n (down ${FLAP_DOWN} s) at step $(step_now)"
      measure_resync "$(now)" "flap-$n"
    done
    ((n > 0)) || { echo "the run ended before zone1's link flapped"; exit 1; }
    ;;
  trainer-restart | trainer-wipe)
    wait_step "$FAULT_AT" || true
    pid=$(trainer_pid)
    [ -n "$pid" ] || { echo "no trainer in ${P}trainer"; exit 1; }
    if [ "$FAULT" = trainer-wipe ]; then
      kill -STOP "$pid"  # so that the simulator restarts it only once the book is gone
      rm -f "$state"/trainer/book.sqlite*
    fi
    kill -9 "$pid"
    echo "trainer killed ($FAULT) at step $(step_now)"
    measure_resync "$(now)" "$FAULT"
    ;;
  loss) ;;
  delay | jitter | reorder) wait_step $((DAYS * STEPS_PER_DAY)) || true ;;
  *) echo "netns_lan: unknown FAULT $FAULT"; exit 2 ;;
esac

rc=0
wait "$sim_pid" || rc=$?
sim_pid=
wall=$(elapsed "$start")
[ $rc -eq 0 ] || { echo "the run failed ($rc)"; tail -20 "$OUT/run.log"; tail -n 5 "$state"/*.log; exit 1; }

status=0
if [ "$FAULT" = loss ]; then
  dropped=0
  for h in "${HOSTS[@]}"; do
    d=$(ip netns exec "$P$h" nft list table inet lanloss | awk '/counter packets/ {for (i = 1; i < NF; i++) if ($i == "packets") print $(i + 1)}')
    dropped=$((dropped + d))
  done
  echo "nftables dropped $dropped received packets ($LOSS %)"
  ((dropped > 0)) || { echo "no packet was dropped"; status=1; }
fi
misses=$(jq .setpoint_misses "$OUT/run.json")
restarts=$(jq .restarts "$OUT/run.json")
[ "$misses" = 0 ] || { echo "$misses set-points missed"; status=1; }
for z in zone0 zone1; do
  cols="seq, step_time, outdoor_c, solar_w_m2, indoor_rh_pct, indoor_c, action, next_outdoor_c, next_solar_w_m2,"
  cols+=" next_indoor_rh_pct, next_indoor_c, energy_kwh, pmv, next_pmv, terminal, setpoint_c"
  q "$state/$z/book.sqlite" "SELECT $cols FROM transitions WHERE zone_id = '$z' ORDER BY seq" > "$OUT/$z.agent.rows"
  q "$state/trainer/book.sqlite" "SELECT $cols FROM transitions WHERE zone_id = '$z' ORDER BY seq" > "$OUT/$z.trainer.rows"
  n=$(wc -l < "$OUT/$z.agent.rows")
  lost=$(comm -23 <(sort "$OUT/$z.agent.rows") <(sort "$OUT/$z.trainer.rows") | wc -l)
  extra=$(comm -13 <(sort "$OUT/$z.agent.rows") <(sort "$OUT/$z.trainer.rows") | wc -l)
  dup=$(q "$state/trainer/book.sqlite" "SELECT COUNT(*) - COUNT(DISTINCT seq) FROM transitions WHERE zone_id = '$z'")
  fallbacks=$(q "$state/$z/book.sqlite" "SELECT state FROM resume_state" | awk '$1 == "agent.remote_fallbacks" {print $2}')
  echo "$z: $n transitions, trainer's book: $lost lost, $extra not the agent's, $dup duplicated;" \
    "remote retrains $(remote_answered "$z"), local fallbacks $fallbacks"
  ((n > 0 && lost == 0 && extra == 0 && dup == 0)) || status=1
  if [ "$FAULT" = flap-trainer ] && [ $z = zone1 ] && ((fallbacks == 0)); then
    echo "zone1 never trained locally: the flaps did not cut it off from the trainer"
    status=1
  fi
  if [[ $FAULT = *partition ]] && ((fallbacks == 0)); then
    echo "$z never trained locally: no retrain fell inside the cut"
    status=1
  fi
  ((n == 0)) && echo "$z recorded no transition"
done
if [ -n "$cut_growth" ] && ((cut_growth > 0)); then
  echo "the trainer's book grew while the gateway was cut off: the cut did not partition the LAN"
  status=1
fi
while read -r label book remote; do
  [ "$book" != none ] && [ "$remote" != none ] || { echo "$label: did not resynchronise before the run ended"; status=1; }
done < "$OUT/resync.txt"
if [ "$delay_by" = queue ]; then
  released=0 overtaken=0
  for i in "${!HOSTS[@]}"; do
    h=${HOSTS[i]}
    # The kernel's own count: packets dropped because the queue or its socket was full.
    read -r full sock < <(ip netns exec "$P$h" awk '$1 == 0 {print $6, $7}' /proc/net/netfilter/nfnetlink_queue) || true
    # It exits 0 only when told to; a queue that died during the run reports its status here.
    kill "${queue_pids[i]}" 2> /dev/null || true
    wait "${queue_pids[i]}" || { echo "the delay queue on $h died during the run ($?)"; status=1; }
    line=$(grep '^plugtherm-delay-queue: released' "$OUT/delay-queue-$h.log" || true)
    read -r r o < <(awk '{print $3, $5}' <<< "$line")
    echo "$h: ${line#plugtherm-delay-queue: }; the kernel dropped ${full:-?} (queue full), ${sock:-?} (socket full)"
    ((${r:-0} > 0)) || { echo "the delay queue on $h released nothing: the run's packets did not pass it"; status=1; }
    released=$((released + ${r:-0})) overtaken=$((overtaken + ${o:-0}))
  done
  queue_pids=()
  echo "delay queues: $released packets held ${DELAY_MS} ms + [0, ${JITTER_MS}] ms, $overtaken overtaken"
  if [ "$FAULT" = reorder ] && ((overtaken == 0)); then echo "no packet was overtaken: nothing reordered"; status=1; fi
fi
case $FAULT in none | loss | delay | jitter | reorder) ;; *) [ -s "$OUT/resync.txt" ] || { echo "no resynchronisation was measured"; status=1; } ;; esac
echo "netns LAN ($PROFILE, fault $FAULT): wall ${wall} s, misses $misses, restarts $restarts, status $status"
[ $status -eq 0 ] || tail -n 5 "$state"/*.log
exit $status
