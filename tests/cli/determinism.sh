#!/usr/bin/env bash
# Same scenario + seed => byte-identical outputs (summary.json up to its wall-clock fields);
# another seed => different ones.
set -euo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"
"$bin" run "$scenario" --seed 77 --targets 5 --out "$out/a" > /dev/null
"$bin" run "$scenario" --seed 77 --targets 5 --out "$out/b" > /dev/null
"$bin" run "$scenario" --seed 78 --targets 5 --out "$out/c" > /dev/null
for f in trajectories.csv controls.csv target.csv detections.csv contacts.csv; do
  cmp "$out/a/$f" "$out/b/$f"
done
strip() { grep -v '_seconds' "$1"; }
diff <(strip "$out/a/summary.json") <(strip "$out/b/summary.json")
if cmp -s "$out/a/target.csv" "$out/c/target.csv"; then echo "seed did not change the track"; exit 1; fi
if cmp -s "$out/a/trajectories.csv" "$out/c/trajectories.csv"; then echo "seed did not change starts"; exit 1; fi
echo "ok: byte-identical for one seed, different for another"
