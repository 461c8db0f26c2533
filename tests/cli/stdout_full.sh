#!/usr/bin/env bash
# A failed write to standard output is exit 1 with "error: cannot write to standard output:
# REASON", for every command (and --help, --version); before, `coverage ... > /dev/full`,
# validate and run exited 0. Skipped where /dev/full is missing.
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/hardening_common.sh"
[ -e /dev/full ] || { echo "skipped: no /dev/full"; exit 0; }
full() {  # full ARGS...: exit 1 and the message with stdout on /dev/full
  timeout 60 "$bin" "$@" > /dev/full 2> "$out/stderr"; local got=$?
  [ "$got" -eq 1 ] || { cat "$out/stderr"; fail "exit $got, expected 1: $*"; }
  grep -q "^error: cannot write to standard output: No space left on device$" "$out/stderr" ||
    { cat "$out/stderr"; fail "message: $*"; }
}
full validate "$out/s.yaml"
full coverage "$out/s.yaml" --time 1 --at 100,100 --radius 5
full run "$out/s.yaml" --out "$out/run"
full plan "$out/s.yaml" --out "$out/plan"
full figure "$out/s.yaml" --out "$out/figure"
full montecarlo "$out/s.yaml" --planners grid --initial-conditions 1 --targets 5 --no-plots \
  --out "$out/mc"
full --help
full --version
full run --help
# A good run with a working stdout still exits 0 and prints its line.
"$bin" validate "$out/s.yaml" > "$out/stdout" || fail "validate"
tail -n 1 "$out/stdout" | grep -q '^ok$' || fail "validate's summary"
echo "ok: a failed write to standard output exits 1 and says so"
