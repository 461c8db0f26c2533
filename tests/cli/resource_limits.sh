#!/usr/bin/env bash
# Resource limits (docs/hardening.md, "Resource limits"): sizes beyond the machine are refused
# up front with exit 2 and a message saying what to change, and nothing is written.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect PATTERN -- ARGS...: exit 2 within a few seconds, the message, no output
  local pattern=$1; shift 2
  timeout 20 "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  [ "$got" -eq 2 ] || { cat "$out/stderr"; fail "exit $got, expected 2: $*"; }
  grep -qE -- "$pattern" "$out/stderr" || { cat "$out/stderr"; fail "stderr lacks '$pattern': $*"; }
  [ ! -e "$out/o" ] || fail "a refused run wrote output: $*"
}
# Scenario sizes: file:line:col: key: what to change.
{ cat "$scenario"; printf 'coverage:\n  cell_size: 0.005\n'; } > "$out/cells.yaml"
expect "cells.yaml:[0-9]+:[0-9]+: coverage.cell_size: the belief grid would have .* raise coverage.cell_size" \
  -- "$bin" run "$out/cells.yaml" --out "$out/o"
sed 's/^time_step: 0.1/time_step: 0.00000005/' "$scenario" > "$out/steps.yaml"
expect "steps.yaml:[0-9]+:[0-9]+: time_step: gives 1e\+09 steps" -- "$bin" validate "$out/steps.yaml"
sed 's/^time_step: 0.1/time_step: 0.000001/' "$scenario" > "$out/record.yaml"
expect "time_step: a mission record of 50000000 steps .* use a longer time_step" \
  -- "$bin" plan "$out/record.yaml" --out "$out/o"
sed 's/count: 20 /count: 10000000 /' "$scenario" > "$out/sensors.yaml"
expect "sensors\[0\].count: brings the vehicles to 1e\+07" -- "$bin" validate "$out/sensors.yaml"
# The direct NLP's size (n = 1000 at K = 100: 4e5 variables).
sed 's/count: 20 /count: 1000 /' "$scenario" > "$out/n1000.yaml"
"$bin" validate "$out/n1000.yaml" > /dev/null || fail "n = 1000 must stay allowed"
expect "planner.params.steps: the direct NLP would have 4e\+05 variables" \
  -- "$bin" plan "$out/n1000.yaml" --planner direct --out "$out/o"
expect "planner.params.steps: the direct NLP would have 4e\+05 variables" -- "$bin" montecarlo \
  "$out/n1000.yaml" --planners direct --initial-conditions 1 --targets 1 --no-plots --out "$out/o"
# SLSQP's dense NLP (paper_fig5 at K = 100: 4000 controls); Ipopt takes the same problem.
expect "planner.params.solver: SLSQP's dense NLP would have 4e\+03 variables" \
  -- "$bin" plan "$scenario" --planner direct --param solver=slsqp --out "$out/o"
# Command-line sizes: the option and what to change.
expect "--targets 1e\+06: a mission record .* use fewer" \
  -- "$bin" run "$scenario" --targets 1000000 --out "$out/o"
expect "--initial-conditions: 1e\+06 conditions x 5 planners" -- "$bin" montecarlo "$scenario" \
  --planners vim,potential,greedy,grid,random --initial-conditions 1000000 --no-plots --out "$out/o"
expect "--targets: 100 conditions x 1 planners x 1e\+07 targets" -- "$bin" montecarlo "$scenario" \
  --planners grid --initial-conditions 100 --targets 10000000 --no-plots --out "$out/o"
expect "--fps 1000 and --size 8192x8192 give 5e\+04 frames" \
  -- "$bin" run "$scenario" --out "$out/o" --video "$out/v.mp4" --fps 1000 --size 8192x8192
[ ! -e "$out/v.mp4" ] || fail "a refused video was written"
echo "ok: sizes beyond the limits refused up front with exit 2 and nothing written"
