#!/usr/bin/env bash
# `figure` writes the Fig. 4/5-style trajectories.png and the Fig. 6-style controls.png.
set -euo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
size() {  # width and height from the PNG header
  od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}'
}
"$bin" figure "$scenario" --planner grid --out "$out/fig" --sensor 3 --width 1600 > "$out/log"
[ "$(ls "$out/fig" | sort | tr '\n' ' ')" = "controls.png trajectories.png " ] \
  || fail "unexpected files: $(ls "$out/fig")"
[ "$(size "$out/fig/controls.png")" = "1400x800" ] || fail "controls.png is $(size "$out/fig/controls.png")"
case "$(size "$out/fig/trajectories.png")" in 1600x*) ;; *) fail "trajectories.png width" ;; esac
set +e
"$bin" figure "$scenario" --out "$out/bad" --sensor 99 2> "$out/err"; code=$?
set -e
[ "$code" -eq 2 ] && grep -q "\-\-sensor 99" "$out/err" || fail "--sensor 99 gave exit $code"
[ ! -e "$out/bad" ] || fail "a rejected figure wrote output"
echo "ok: trajectories.png and controls.png"
