#!/usr/bin/env bash
# `figure` writes the Fig. 4/5-style trajectories.png and the Fig. 6-style controls.png, and
# both as data: trajectories.csv, panels.csv (the four instants) and controls.csv.
set -euo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
size() {  # width and height from the PNG header
  od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}'
}
"$bin" figure "$scenario" --planner grid --out "$out/fig" --sensor 3 --width 1600 > "$out/log"
[ "$(ls "$out/fig" | sort | tr '\n' ' ')" = \
  "controls.csv controls.png panels.csv trajectories.csv trajectories.png " ] \
  || fail "unexpected files: $(ls "$out/fig")"
[ "$(size "$out/fig/controls.png")" = "1400x800" ] || fail "controls.png is $(size "$out/fig/controls.png")"
case "$(size "$out/fig/trajectories.png")" in 1600x*) ;; *) fail "trajectories.png width" ;; esac
# The data behind them: K = 500 steps, 9 vehicles; the panels at 1/4 .. 4/4 of the horizon; the
# controls of all 9 vehicles, one row per step each, within the bounds.
[ "$(wc -l < "$out/fig/trajectories.csv")" -eq $((1 + 501 * 9)) ] || fail "trajectories.csv rows"
[ "$(tail -n +2 "$out/fig/panels.csv" | cut -d, -f2 | tr '\n' ' ')" = "125 250 375 500 " ] \
  || fail "panels.csv: $(cat "$out/fig/panels.csv")"
awk -F, 'NR > 1 { n++; if ($4 < -1 || $4 > 1 || $5 < -1 || $5 > 1) bad++ }
  END { exit !(n == 500 * 9 && bad == 0) }' "$out/fig/controls.csv" || fail "controls.csv"
grep -q '^0,0,0,' "$out/fig/trajectories.csv" || fail "trajectories.csv starts at step 0"
set +e
"$bin" figure "$scenario" --out "$out/bad" --sensor 99 2> "$out/err"; code=$?
set -e
[ "$code" -eq 2 ] && grep -q "\-\-sensor 99" "$out/err" || fail "--sensor 99 gave exit $code"
[ ! -e "$out/bad" ] || fail "a rejected figure wrote output"
echo "ok: trajectories.png, controls.png and their data"
