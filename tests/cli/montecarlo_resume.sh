#!/usr/bin/env bash
# A montecarlo run killed at any moment (SIGKILL twice, with a torn record, or SIGINT) and
# resumed gives outputs byte-identical to an uninterrupted run, and loses no finished condition.
set -euo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
args=(montecarlo "$scenario" --planners grid,random --initial-conditions 24 --targets 2000 --seed 3)
"$bin" "${args[@]}" --threads 2 --out "$out/ref" > /dev/null

# SIGKILL after 3 records (the header and 2 conditions), resume, SIGKILL again, resume.
"$bin" "${args[@]}" --threads 1 --out "$out/kill" > /dev/null 2>&1 &
pid=$!
wait_records "$out/kill" 3 $pid
kill -9 $pid
wait $pid || true
before=$(records "$out/kill")
"$bin" "${args[@]}" --threads 2 --out "$out/kill" --resume > /dev/null 2>&1 &
pid=$!
wait_records "$out/kill" $((before + 4)) $pid
kill -9 $pid
wait $pid || true
[ "$(records "$out/kill")" -ge $((before + 4)) ] || { echo "lost a finished condition"; exit 1; }
printf 'TCMJC\x40\x00\x00' >> "$out/kill/journal.tcmj"  # a torn record, as a kill mid-write leaves
"$bin" "${args[@]}" --threads 1 --out "$out/kill" --resume > /dev/null 2> "$out/kill.err"
grep -q 'torn record' "$out/kill.err"
same_outputs "$out/ref" "$out/kill"

# SIGINT (Ctrl-C) mid-run, then resume. Job control on: a non-interactive shell would start
# the background run with SIGINT ignored.
set -m
"$bin" "${args[@]}" --threads 2 --out "$out/int" > /dev/null 2>&1 &
pid=$!
wait_records "$out/int" 5 $pid
kill -INT $pid
status=0
wait $pid || status=$?
[ $status -ne 0 ] || { echo "SIGINT did not stop the run"; exit 1; }
"$bin" "${args[@]}" --threads 2 --out "$out/int" --resume > /dev/null
set +m
same_outputs "$out/ref" "$out/int"

# Resuming a finished run only regenerates the same outputs.
"$bin" "${args[@]}" --threads 1 --out "$out/int" --resume > /dev/null
same_outputs "$out/ref" "$out/int"
echo "ok: killed and resumed runs match the uninterrupted one"
