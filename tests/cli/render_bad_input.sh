#!/usr/bin/env bash
# Bad render options exit 2 with a clear message before any work and write nothing; a missing
# ffmpeg names the Debian package.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect PATTERN -- ARGS...
  local pattern=$1; shift 2
  "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  [ "$got" -eq 2 ] || { cat "$out/stderr"; fail "exit $got, expected 2: $*"; }
  grep -q -- "$pattern" "$out/stderr" || { cat "$out/stderr"; fail "stderr lacks '$pattern': $*"; }
  [ ! -e "$out/run" ] || fail "a rejected run wrote its record: $*"
  [ ! -e "$out/v.mp4" ] || fail "a rejected run wrote a video: $*"
}
expect "even width and height" -- "$bin" run "$scenario" --out "$out/run" --video "$out/v.mp4" --size 641x360
expect "WIDTHxHEIGHT" -- "$bin" run "$scenario" --out "$out/run" --video "$out/v.mp4" --size big
expect "within 16..8192" -- "$bin" run "$scenario" --out "$out/run" --frames "$out/f" --size 8x8
expect "fps must be" -- "$bin" run "$scenario" --out "$out/run" --video "$out/v.mp4" --fps 0
expect "fps must be" -- "$bin" run "$scenario" --out "$out/run" --video "$out/v.mp4" --fps -3
expect "need --video or --frames" -- "$bin" run "$scenario" --out "$out/run" --fps 10
expect "does not exist" -- "$bin" run "$scenario" --out "$out/run" --video "$out/nodir/v.mp4"
expect "does not exist" -- "$bin" run "$scenario" --out "$out/run" --video /etc/hostname/v.mp4
mkdir -p "$out/full" && touch "$out/full/x.png"
expect "already holds files" -- "$bin" run "$scenario" --out "$out/run" --frames "$out/full"
# ffmpeg missing from PATH: exit 2 naming the package, before the mission runs.
expect "Debian package ffmpeg" -- env PATH=/nonexistent "$bin" run "$scenario" --out "$out/run" \
  --video "$out/v.mp4"
# An odd size is fine for PNG frames alone.
"$bin" run "$scenario" --out "$out/run_odd" --frames "$out/odd" --fps 0.1 --size 101x57 \
  > /dev/null || fail "odd-sized PNG frames"
[ "$(ls "$out/odd" | wc -l)" -eq 5 ] || fail "expected 5 frames at 0.1 fps over 50 s"
echo "ok: bad render options rejected with exit 2 and nothing written"
