#!/usr/bin/env bash
# `cmake --install` into a fresh prefix, then the out-of-tree example examples/custom_planner
# finds the installed package, registers its planner and runs it through the world and the
# Monte-Carlo engine.
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$source/examples/custom_planner" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/build" -j 2 > /dev/null
"$work/build/custom_planner" "$source/scenarios/paper_fig5.yaml" "$work/mc" > "$work/stdout.txt"
cat "$work/stdout.txt"
grep -q '^mission: ' "$work/stdout.txt"
grep -q '^gradient_ascent ' "$work/stdout.txt"
# The Monte-Carlo folder holds the same files as `trackcover montecarlo`, with all four planners.
for f in summary.json pd_vs_time.csv per_condition.csv report.md journal.tcmj; do
  [ -s "$work/mc/$f" ] || { echo "missing $f"; exit 1; }
done
/usr/bin/python3 - "$work/mc/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
names = s["planner_order"]
assert names == ["gradient_ascent", "greedy", "grid", "random"], names
PY
echo "ok: the installed package builds and runs an out-of-tree planner"
