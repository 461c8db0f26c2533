#!/usr/bin/env bash
# The direct planner (Ipopt with Debian's sequential MUMPS, which is not reentrant) on two
# Monte-Carlo threads: once two solves at a time crashed MUMPS ("PB allocation in
# DMUMPS_LOAD_INIT"); now they take turns and the outputs equal the one-thread run's.
set -euo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
mkdir -p "$out"
# paper_fig4 with a small direct NLP (10 planner steps, 15 Ipopt iterations): seconds a plan.
/usr/bin/python3 - "$scenario" "$out/direct.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
start = text.index("\nplanner:")
end = text.index("\n", text.index("name:", start))
open(sys.argv[2], "w").write(text[:start] + "\nplanner: {name: direct, params: {steps: 10, "
                             "max_iterations: 15}}" + text[end:])
PY
# Two conditions on two threads: a worker per condition (ConditionPool), each planning direct
# first, so both reach a solve at once.
args=(montecarlo "$out/direct.yaml" --planners direct,grid --initial-conditions 2 --targets 5)
"$bin" "${args[@]}" --threads 1 --out "$out/one" > /dev/null 2>&1
"$bin" "${args[@]}" --threads 2 --out "$out/two" > /dev/null 2>&1
same_outputs "$out/one" "$out/two"
echo "ok: direct on two threads matches one thread"
