#!/usr/bin/env bash
# Runs the README's full test command (ctest -j 2 on a Release build) N times in a row on a
# fresh clone of one commit, as issue 23 asks ("ten full test runs in a row"), and writes one
# line per run: its number, start time, exit code, wall seconds and ctest's summary; a failing
# run keeps its log. Stops at the first failure unless --keep-going.
#   scripts/test-runs.sh [--keep-going] [N] [COMMIT]   (N 10, COMMIT HEAD; work in $WORK, default
#                                                     /tmp/plugtherm-runs; summary $WORK/runs.txt)
# Run it on an otherwise idle machine: the tests' waits are generous, but a full rebuild beside
# them once cost a test its only volatile answer (EdgeAgentClock, session 12).
set -euo pipefail
cd "$(dirname "$0")/.."
keep_going=0
if [[ ${1:-} == --keep-going ]]; then keep_going=1; shift; fi
N=${1:-10}
COMMIT=$(git rev-parse "${2:-HEAD}")
WORK=${WORK:-/tmp/plugtherm-runs}
[[ $N =~ ^[0-9]+$ ]] && ((N >= 1)) || { echo "test-runs: N must be a count, not '$N'" >&2; exit 2; }
rm -rf "$WORK" && mkdir -p "$WORK"
git clone -q --no-local "$PWD" "$WORK/src"
git -C "$WORK/src" checkout -q "$COMMIT"
cmake -S "$WORK/src" -B "$WORK/src/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$WORK/build.log" 2>&1
cmake --build "$WORK/src/build" >> "$WORK/build.log" 2>&1
echo "commit $COMMIT, $N runs of ctest -j 2, $(nproc) cores" | tee "$WORK/runs.txt"
failed=0
for i in $(seq 1 "$N"); do
  start=$(date +%s)
  rc=0
  ctest --test-dir "$WORK/src/build" --output-on-failure -j 2 > "$WORK/run_$i.log" 2>&1 || rc=$?
  summary=$(grep -E "tests passed" "$WORK/run_$i.log" | tail -1)
  echo "run $i $(date -u -d @"$start" +%H:%M) rc=$rc $(($(date +%s) - start)) s: $summary" | tee -a "$WORK/runs.txt"
  if ((rc == 0)); then rm "$WORK/run_$i.log"; else failed=$((failed + 1)); ((keep_going)) || break; fi
done
echo "$failed failed" | tee -a "$WORK/runs.txt"
((failed == 0))
