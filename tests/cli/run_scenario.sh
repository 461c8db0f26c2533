#!/usr/bin/env bash
# A scenario runs end to end and writes every output file, with sane contents.
set -euo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"
"$bin" run "$scenario" --out "$out" --targets 3 > "$out.log"
for f in trajectories.csv controls.csv target.csv detections.csv contacts.csv summary.json; do
  [ -s "$out/$f" ] || { echo "missing or empty: $f"; exit 1; }
done
# K + 1 snapshots of n vehicles, K steps of controls, all controls within [-1, 1].
steps=$(grep -o '"steps": [0-9]*' "$out/summary.json" | grep -o '[0-9]*$')
n=$(grep -o '"sensors": [0-9]*' "$out/summary.json" | grep -o '[0-9]*$')
[ "$(($(wc -l < "$out/trajectories.csv") - 1))" -eq $(((steps + 1) * n)) ] || { echo "bad trajectory rows"; exit 1; }
[ "$(($(wc -l < "$out/controls.csv") - 1))" -eq $((steps * n)) ] || { echo "bad control rows"; exit 1; }
awk -F, 'NR > 1 && ($4 < -1 || $4 > 1 || $5 < -1 || $5 > 1) { bad = 1 } END { exit bad }' "$out/controls.csv" \
  || { echo "control outside [-1, 1]"; exit 1; }
if grep -qiE 'nan|inf' "$out"/*.csv; then echo "non-finite value in output"; exit 1; fi
echo "ok: $scenario ($n sensors, $steps steps)"
