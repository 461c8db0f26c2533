#!/usr/bin/env bash
# --loop both: byte-identical outputs for --threads 1 and 2 and after a kill + --resume; the
# open-loop rows are those of an open-only run; planners that do not react (grid, random) give
# the same detection figures in both loops, row for row.
set -euo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
mkdir -p "$out"
# Every track is a mission here: 0.5 s steps and 4 m cells keep the runs (and their belief
# precomputation) cheap, and change none of the properties checked.
coarse="$out/coarse.yaml"
sed 's/^time_step: 0.1$/time_step: 0.5/' "$scenario" > "$coarse"
grep -q '^time_step: 0.5$' "$coarse" || { echo "no time_step line to coarsen"; exit 1; }
grep -q '^coverage:' "$coarse" || echo "coverage: {cell_size: 4}" >> "$coarse"
args=(montecarlo "$coarse" --planners grid,random --initial-conditions 10 --targets 12 --seed 4)
"$bin" "${args[@]}" --loop both --threads 1 --out "$out/t1" > /dev/null
"$bin" "${args[@]}" --loop both --threads 2 --out "$out/t2" > /dev/null
same_outputs "$out/t1" "$out/t2"
for f in fig_loop.png plots/fig_loop.gp; do [ -s "$out/t1/$f" ] || { echo "missing $f"; exit 1; }; done
grep -q '"loop": "both"' "$out/t1/summary.json"
grep -q 'trackcover montecarlo .* --loop both' "$out/t1/report.md"
grep -q '^| grid | ' "$out/t1/report.md"  # the open/closed side-by-side table

# The open loop (the default) gives the both-run's open rows, byte for byte.
"$bin" "${args[@]}" --threads 2 --out "$out/open" --no-plots > /dev/null
[ ! -e "$out/open/plots/fig_loop.csv" ] || { echo "an open-only run drew fig_loop"; exit 1; }
grep -q '"loop": "open"' "$out/open/summary.json"
for f in pd_vs_time.csv per_condition.csv detections.csv; do
  diff <(grep -v ':closed,' "$out/t1/$f") "$out/open/$f" || { echo "open rows differ: $f"; exit 1; }
done
# Neither planner reacts: the closed loop flies each track and finds the open loop's figures.
rows() { grep "^$1," "$out/t1/$2" | cut -d, -f2- | grep -v ',analytic,'; }
for p in grid random; do
  for f in pd_vs_time.csv detections.csv; do
    diff <(rows $p $f) <(rows $p:closed $f) > /dev/null || { echo "$p:closed differs: $f"; exit 1; }
  done
done

# SIGKILL after 3 records (the header and 2 conditions), then --resume.
"$bin" "${args[@]}" --loop both --threads 1 --out "$out/kill" > /dev/null 2>&1 &
pid=$!
wait_records "$out/kill" 3 $pid
kill -9 $pid || { echo "the run ended before it could be killed"; exit 1; }
wait $pid || true
[ "$(records "$out/kill")" -lt 11 ] || { echo "the kill came after the last condition"; exit 1; }
"$bin" "${args[@]}" --loop both --threads 2 --out "$out/kill" --resume > /dev/null 2>&1
same_outputs "$out/t1" "$out/kill"
echo "ok: closed-loop outputs reproducible across threads and resume; open rows unchanged"
