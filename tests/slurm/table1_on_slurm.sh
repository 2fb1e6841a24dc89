#!/usr/bin/env bash
# slurm.table1_equals_in_process: `plugtherm-sim table1 --slurm` on a single-node Slurm of this
# machine writes the in-process table to the last digit (its JSON, its Markdown but for the
# line quoting the wall time, and every figure's data, figure 3's day trajectories among them),
# every run having been one task of the array.
#   table1_on_slurm.sh SIM DATA WORK
set -euo pipefail
SIM=$1 DATA=$2 WORK=$3
[ "$(id -u)" = 0 ] || { echo "skipped: a single-node Slurm needs root"; exit 77; }
source "$(dirname "$0")/single_node.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
slurm_start "$WORK/cluster"
args=(table1 --building "$DATA/buildings/athens_office.toml" --weather "$DATA/weather/GRC_Athens.167160_IWEC.epw"
      --days 3 --seed 4)
"$SIM" "${args[@]}" --threads 2 --out "$WORK/here" > "$WORK/here.log" 2>&1
echo "in-process: $SECONDS s"
"$SIM" "${args[@]}" --slurm "$WORK/sweep" --out "$WORK/slurm" > "$WORK/slurm.log" 2>&1 \
  || { tail -5 "$WORK/slurm.log"; tail -3 "$WORK"/sweep/task_*.log | tail -20; exit 1; }
runs=$(sed -nE 's/^table1: ([0-9]+) runs as a Slurm job array.*/\1/p' "$WORK/slurm.log")
results=$(ls "$WORK"/sweep/result_*.json | wc -l)
echo "runs $runs, results $results"
[ "$runs" -gt 40 ] && [ "$results" = "$runs" ] || { echo "not every run was a task of the array"; exit 1; }
grep -L '"slurm_array_task_id":"[0-9]' "$WORK"/sweep/result_*.json | grep . && { echo "a result without its task id"; exit 1; }
for f in table1.json fig3_day.dat fig4_td.dat fig5_energy_comfort.dat; do
  [ -s "$WORK/here/$f" ] || { echo "in-process run wrote no $f"; exit 1; }
  cmp "$WORK/here/$f" "$WORK/slurm/$f" || { echo "$f differs"; diff "$WORK/here/$f" "$WORK/slurm/$f" | head; exit 1; }
done
untimed() { sed -E 's/(Made by `plugtherm-sim table1`) in [0-9]+ s/\1/' "$1"; }
diff <(untimed "$WORK/here/table1.md") <(untimed "$WORK/slurm/table1.md") || { echo "table1.md differs"; exit 1; }
echo "the Slurm table equals the in-process one"
echo "on Slurm: $SECONDS s"
