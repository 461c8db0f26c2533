#!/usr/bin/env bash
# Bad montecarlo input exits 2 with a message and writes nothing; --resume refuses a missing
# journal and a journal written by other arguments.
set -euo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
mkdir -p "$out"
expect_2() {  # expect_2 MESSAGE-REGEX ARGS...
  local pattern=$1 status=0
  shift
  "$bin" montecarlo "$@" > /dev/null 2> "$out/err" || status=$?
  [ $status -eq 2 ] || { echo "exit $status, wanted 2: $*"; cat "$out/err"; exit 1; }
  grep -Eq "$pattern" "$out/err" || { echo "no '$pattern' in:"; cat "$out/err"; exit 1; }
}
small=(--initial-conditions 2 --targets 50 --no-plots)
expect_2 "unknown planner 'nope'" "$scenario" --planners grid,nope --out "$out/a" "${small[@]}"
expect_2 "listed twice" "$scenario" --planners grid,grid --out "$out/a" "${small[@]}"
expect_2 "initial-conditions" "$scenario" --initial-conditions 0 --out "$out/a"
expect_2 "targets" "$scenario" --targets 0 --out "$out/a"
expect_2 "not a condition index" "$scenario" --planners grid --conditions 5 --out "$out/a" "${small[@]}"
expect_2 "nothing to resume" "$scenario" --planners grid --resume --out "$out/a" "${small[@]}"
expect_2 "pick one" "$scenario" --planners grid --resume --force --out "$out/a" "${small[@]}"
expect_2 "error: --loop: expected open, closed or both, got 'sideways'" "$scenario" --loop sideways \
  --out "$out/a" "${small[@]}"
expect_2 "loop: an empty value" "$scenario" --loop '' --out "$out/a" "${small[@]}"
expect_2 "No such file|cannot|not" "$out/missing.yaml" --out "$out/a"
[ ! -e "$out/a" ] || { echo "a refused run created its output directory"; exit 1; }

"$bin" montecarlo "$scenario" --planners grid --out "$out/done" "${small[@]}" > /dev/null
expect_2 "already holds files" "$scenario" --planners grid --out "$out/done" "${small[@]}"
expect_2 "different run" "$scenario" --planners grid --out "$out/done" --resume \
  --initial-conditions 2 --targets 51 --no-plots
expect_2 "different run" "$scenario" --planners grid,random --out "$out/done" --resume "${small[@]}"
expect_2 "different run" "$scenario" --planners grid --seed 9 --out "$out/done" --resume "${small[@]}"
expect_2 "planners: the journal has grid, this run grid:closed" "$scenario" --planners grid \
  --loop closed --out "$out/done" --resume "${small[@]}"
# --force starts over; the same arguments resume.
"$bin" montecarlo "$scenario" --planners grid --out "$out/done" --resume "${small[@]}" > /dev/null
"$bin" montecarlo "$scenario" --planners random --out "$out/done" --force "${small[@]}" > /dev/null
grep -q '^random,' "$out/done/per_condition.csv"
if grep -q '^grid,' "$out/done/per_condition.csv"; then echo "--force kept the old rows"; exit 1; fi
echo "ok: bad montecarlo input exits 2"
