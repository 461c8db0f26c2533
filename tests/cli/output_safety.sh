#!/usr/bin/env bash
# Output safety (docs/hardening.md, "Output safety"): one directory policy for every command,
# and a write that fails (a full disk) exits 1 naming the file, leaving no temporary behind.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# A fast scenario: paper_fig5 over 2 s with 4 sensors.
sed 's/^horizon:.*/horizon: {t0: 0, tf: 2}/; s/count: 20 /count: 4 /' "$scenario" |
  awk '/^  intervals:/ { print; print "    - start: 0\n      end: 2\n      heading: {distribution: uniform, low: -pi/3, high: -pi/6}\n      speed: {distribution: uniform, low: 13, high: 16}"; skip = 1; next }
       skip && /^sensors:/ { skip = 0 } !skip' > "$out/s.yaml"
"$bin" validate "$out/s.yaml" > /dev/null || fail "test scenario"
# Another run's directory is refused by every command, untouched, unless --force.
mkdir -p "$out/other" && echo keep > "$out/other/notes.txt"
refuses() {  # refuses ARGS...: exit 2, the message, and the directory untouched
  "$bin" "$@" > /dev/null 2> "$out/stderr"; local got=$?
  [ "$got" -eq 2 ] || { cat "$out/stderr"; fail "exit $got, expected 2: $*"; }
  grep -q "already holds files" "$out/stderr" || { cat "$out/stderr"; fail "message: $*"; }
  [ "$(ls "$out/other")" = "notes.txt" ] || fail "touched another run's directory: $*"
}
refuses run "$out/s.yaml" --out "$out/other"
refuses plan "$out/s.yaml" --out "$out/other"
refuses figure "$out/s.yaml" --planner grid --out "$out/other"
refuses montecarlo "$out/s.yaml" --planners grid --initial-conditions 1 --targets 5 --no-plots \
  --out "$out/other"
refuses run "$out/s.yaml" --out "$out/fresh" --frames "$out/other"
[ ! -e "$out/fresh" ] || fail "a refused --frames run wrote its record"
echo x > "$out/afile"
"$bin" run "$out/s.yaml" --out "$out/afile" > /dev/null 2> "$out/stderr"
[ $? -eq 2 ] && grep -q "is not a directory" "$out/stderr" || fail "--out naming a file"
"$bin" run "$out/s.yaml" --out "$out/other" --force > /dev/null || fail "run --force"
[ -s "$out/other/summary.json" ] && [ -e "$out/other/notes.txt" ] || fail "--force: files"
# Frames appear whole: after a run, the directory holds exactly the frames, no staging left.
"$bin" run "$out/s.yaml" --out "$out/r2" --frames "$out/frames" --fps 2 --size 64x48 \
  > /dev/null || fail "frames"
[ "$(ls "$out/frames" | wc -l)" -eq 4 ] || fail "expected 4 frames"
[ -z "$(ls -a "$out" | grep partial)" ] || fail "a staging directory was left"
# A full disk: the temporary of trajectories.csv (the first file written) is made a link to
# /dev/full, whose writes fail with ENOSPC. `exec` keeps the shell's pid, which names it.
if [ -e /dev/full ]; then
  mkdir -p "$out/full"
  bash -c 'ln -s /dev/full "$2/trajectories.csv.tmp.$$"; exec "$1" run "$3" --out "$2" --force' \
    _ "$bin" "$out/full" "$out/s.yaml" > /dev/null 2> "$out/stderr"
  got=$?
  [ "$got" -eq 1 ] || { cat "$out/stderr"; fail "full disk: exit $got, expected 1"; }
  grep -q "^error: cannot write .*trajectories.csv: No space left on device" "$out/stderr" ||
    { cat "$out/stderr"; fail "full disk: message"; }
  [ -z "$(ls -A "$out/full")" ] || { ls -A "$out/full"; fail "full disk: files left behind"; }
fi
echo "ok: one output-directory policy; failed writes exit 1 and leave nothing behind"
