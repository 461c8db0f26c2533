#!/usr/bin/env bash
# Output safety (docs/hardening.md, "Output safety"): a montecarlo folder is held by one run at
# a time. While a run writes it, a second run into it (--resume, --force or neither) exits 2
# naming the folder, and the first finishes with the outputs of an undisturbed run.
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
source "$(dirname "$0")/fast_scenario.sh"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
fast_scenario "$scenario" "$out/s.yaml"
# About 2 s of one-thread work (each condition's record is synced to the journal).
args=(montecarlo "$out/s.yaml" --planners grid --initial-conditions 600 --targets 50 --no-plots)
"$bin" "${args[@]}" --threads 1 --out "$out/ref" > /dev/null || fail "the reference run"
"$bin" "${args[@]}" --threads 1 --out "$out/mc" > /dev/null 2> "$out/first.err" &
pid=$!
wait_records "$out/mc" 3 "$pid" || fail "the first run"
kill -STOP "$pid"  # paused mid-run (still holding the folder), so the timing cannot matter
for mode in --resume --force ""; do
  "$bin" "${args[@]}" --threads 1 --out "$out/mc" $mode > /dev/null 2> "$out/second.err"
  got=$?
  [ "$got" -eq 2 ] || { cat "$out/second.err"; fail "second run ($mode): exit $got, expected 2"; }
  grep -q "$out/mc.*another trackcover run" "$out/second.err" ||
    { cat "$out/second.err"; fail "second run ($mode): message"; }
done
kill -CONT "$pid"
wait "$pid" || { cat "$out/first.err"; fail "the first run failed"; }
# same_outputs expects the plots; --no-plots runs write none.
for f in pd_vs_time.csv per_condition.csv report.md; do
  cmp "$out/ref/$f" "$out/mc/$f" || fail "the first run's $f differs from an undisturbed run's"
done
diff <(strip_timing "$out/ref/summary.json") <(strip_timing "$out/mc/summary.json") ||
  fail "summary.json differs"
# Once the first run is over, the folder is free again.
"$bin" "${args[@]}" --threads 1 --out "$out/mc" --resume > /dev/null || fail "resume after the end"
echo "ok: a second run into a folder another run holds is refused; the first is intact"
