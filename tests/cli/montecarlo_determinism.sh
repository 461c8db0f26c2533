#!/usr/bin/env bash
# montecarlo outputs are byte-identical for --threads 1 and 2, and a subset of conditions rerun
# alone (--conditions) reproduces those conditions' rows exactly.
set -euo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
args=(montecarlo "$scenario" --planners grid,random --initial-conditions 6 --targets 400 --seed 5)
"$bin" "${args[@]}" --threads 1 --out "$out/t1" > /dev/null
"$bin" "${args[@]}" --threads 2 --out "$out/t2" > /dev/null
same_outputs "$out/t1" "$out/t2"
for f in pd_vs_time.csv per_condition.csv summary.json report.md fig8.png fig7.png; do
  [ -s "$out/t1/$f" ] || { echo "missing $f"; exit 1; }
done
head -1 "$out/t1/pd_vs_time.csv" | grep -qx 'planner,t,metric,mean,sd'
grep -q '"objective_mean"' "$out/t1/summary.json"
grep -q '"plan_seconds_mean"' "$out/t1/summary.json"
"$bin" "${args[@]}" --conditions 4,1 --out "$out/subset" > /dev/null
diff <(grep -E '^(grid|random),(1|4),' "$out/t1/per_condition.csv") \
     <(tail -n +2 "$out/subset/per_condition.csv")
# Another seed gives other conditions.
"$bin" montecarlo "$scenario" --planners grid --initial-conditions 2 --targets 400 --seed 6 \
  --out "$out/other" --no-plots > /dev/null
if cmp -s <(grep '^grid,0,' "$out/t1/per_condition.csv") <(grep '^grid,0,' "$out/other/per_condition.csv"); then
  echo "the seed did not change condition 0"; exit 1
fi
echo "ok: byte-identical across threads; subsets rerun alone"
