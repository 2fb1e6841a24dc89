#!/usr/bin/env bash
# slurm.compare_equals_in_process: `plugtherm-sim compare --slurm` on a single-node Slurm of this
# machine gives the in-process report to the last digit, every run having been one task of the
# array (each result carries its job and task ids and each task its log), and with the
# controller gone it fails instead of running here.
#   compare_on_slurm.sh SIM DATA WORK
set -euo pipefail
SIM=$1 DATA=$2 WORK=$3
# Slurm's daemons run as root here (scripts/setup.sh installs them; CI is root).
[ "$(id -u)" = 0 ] || { echo "skipped: a single-node Slurm needs root"; exit 77; }
source "$(dirname "$0")/single_node.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
slurm_start "$WORK/cluster"
args=(compare --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw"
      --season winter --days 1 --seeds 1 --learning pmv-rule nfq)
"$SIM" "${args[@]}" --threads 2 --json "$WORK/here.json" > "$WORK/here.md" 2> "$WORK/here.log"
echo "in-process: $SECONDS s"
"$SIM" "${args[@]}" --slurm "$WORK/sweep" --json "$WORK/slurm.json" > "$WORK/slurm.md" 2> "$WORK/slurm.log" \
  || { tail -5 "$WORK/slurm.log"; tail -3 "$WORK"/sweep/task_*.log | tail -20; exit 1; }
runs=$(grep -oE '^compare: [0-9]+ runs as a Slurm job array' "$WORK/slurm.log" | grep -oE '[0-9]+')
results=$(ls "$WORK"/sweep/result_*.json | wc -l)
logs=$(ls "$WORK"/sweep/task_*.log | wc -l)
echo "runs $runs, results $results, task logs $logs"
[ "$runs" -gt 40 ] && [ "$results" = "$runs" ] && [ "$logs" = "$runs" ] || { echo "not every run was a task of the array"; exit 1; }
grep -L '"slurm_array_task_id":"[0-9]' "$WORK"/sweep/result_*.json | grep . && { echo "a result without its task id"; exit 1; }
diff <(grep -v wall_seconds "$WORK/here.json") <(grep -v wall_seconds "$WORK/slurm.json") || { echo "the JSON differs"; exit 1; }
diff "$WORK/here.md" "$WORK/slurm.md" || { echo "the report differs"; exit 1; }
echo "the Slurm report equals the in-process one"
echo "on Slurm: $SECONDS s"
slurm_stop
if timeout 300 "$SIM" "${args[@]}" --slurm "$WORK/down" --json "$WORK/down.json" > /dev/null 2> "$WORK/down.log"; then
  echo "compare --slurm succeeded with no controller"; exit 1
fi
grep -q "slurm:" "$WORK/down.log" || { echo "no slurm error:"; cat "$WORK/down.log"; exit 1; }
[ ! -e "$WORK/down.json" ] || { echo "a report without Slurm"; exit 1; }
echo "with the controller gone: $(tail -1 "$WORK/down.log")"
