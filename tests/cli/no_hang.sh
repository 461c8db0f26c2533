#!/usr/bin/env bash
# No hang, no silent wrong number (docs/hardening.md): unstable or too fast vehicles and
# precomputations of hours are refused up front with exit 2 at their key, huge coverage radii
# answer the mass in bounded time, and a truncated normal far in a tail of its parent gives a
# real P_d on every path. Every command runs under a timeout.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect PATTERN -- ARGS...: exit 2 within seconds, the message, no output
  local pattern=$1; shift 2
  timeout 30 "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  [ "$got" -eq 2 ] || { cat "$out/stderr"; fail "exit $got, expected 2: $*"; }
  grep -qE -- "$pattern" "$out/stderr" || { cat "$out/stderr"; fail "stderr lacks '$pattern': $*"; }
  [ ! -e "$out/o" ] || fail "a refused run wrote output: $*"
}
dynamics() {  # dynamics NAME 'MODEL': paper_fig5 with that vehicle model
  sed "s/dynamics: {model: single_integrator, max_speed: 10}/dynamics: $2/" "$scenario" \
    > "$out/$1.yaml"
  grep -qF "dynamics: $2" "$out/$1.yaml" || fail "the edit of $1 did not apply"
}

# Unstable vehicles: refused at A (validate too), where run and plan spun in Box2D before.
dynamics unstable '{model: lti, A: [[0.5,0],[0,0.5]], B: [[10,0],[0,10]]}'
for cmd in validate run plan; do
  args=("$bin" "$cmd" "$out/unstable.yaml"); [ "$cmd" = validate ] || args+=(--out "$out/o")
  expect "unstable.yaml:[0-9]+:[0-9]+: sensors\[0\].dynamics.A: has an eigenvalue with real part 0.5 1/s: the state could grow by exp\(0.5 x 50 s\)" \
    -- "${args[@]}"
done
# Exit 2, not the LQR's "internal error" (exit 1).
dynamics explosive '{model: lti, A: [[1e6,0],[0,1e6]], B: [[10,0],[0,10]]}'
expect "sensors\[0\].dynamics.A: .*more than the limit of 1e\+03" \
  -- "$bin" plan "$out/explosive.yaml" --out "$out/o"
dynamics unsteerable '{model: lti, A: [[0.05,0],[0,0]], B: [[0,0],[0,1]]}'
expect "sensors\[0\].dynamics.A: its unstable eigenvalue 0.05 is out of B's reach" \
  -- "$bin" run "$out/unsteerable.yaml" --out "$out/o"
dynamics fast '{model: single_integrator, max_speed: 1e9}'
expect "sensors\[0\].dynamics.max_speed: gives the vehicle a top speed of up to 1.41e\+09 m/s" \
  -- "$bin" validate "$out/fast.yaml"
# Just inside the growth limit (exp(0.13 x 50) = 665): the mission flies to its end.
dynamics boundary '{model: lti, A: [[0.13,0],[0,0.13]], B: [[10,0],[0,10]]}'
timeout 120 "$bin" run "$out/boundary.yaml" --out "$out/boundary" > /dev/null \
  || fail "the mission at the growth limit did not finish (exit $?)"
[ -s "$out/boundary/summary.json" ] || fail "the mission at the growth limit wrote no summary"

# Precomputations of hours: refused at load, in well under a second of work.
sed 's/fov_radius: 5 /fov_radius: 0.25 /' "$scenario" > "$out/fov.yaml"
expect "fov.yaml:[0-9]+:[0-9]+: region: the target beliefs take about 1.36e\+14 multiply-adds .* set coverage.cell_size above the automatic 0.05 m" \
  -- "$bin" run "$out/fov.yaml" --out "$out/o"
{ cat "$scenario"; printf 'coverage: {cell_size: 0.05}\n'; } > "$out/cell.yaml"
expect "cell.yaml:[0-9]+:[0-9]+: coverage.cell_size: the target beliefs take .* raise coverage.cell_size" \
  -- "$bin" validate "$out/cell.yaml"

# Huge radii: the disk holds all the mass, P_d = 1 to 1e-6 on both paths, in bounded time.
for r in 1000 1e6 1e20; do
  for path in --exact --fast; do
    line=$(timeout 30 "$bin" coverage "$scenario" --time 10 --at 150,100 --radius "$r" $path) \
      || fail "coverage --radius $r $path: exit $?"
    /usr/bin/python3 -c "import json, sys; p = json.loads(sys.argv[1])['p']; sys.exit(0 if 1 - 1e-6 <= p <= 1 else 1)" \
      "$line" || fail "coverage --radius $r $path: $line, expected 1 - 1e-6 <= p <= 1"
  done
done

# A truncated normal 13-16 sd from its mean: a real P_d (it was 0, or exit 1 on a NaN gradient).
sed 's/speed: {distribution: uniform, low: 13, high: 16}/speed: {distribution: truncated_normal, mean: 0, sd: 1, low: 13, high: 16}/' \
  "$scenario" > "$out/tail.yaml"
grep -q "mean: 0, sd: 1, low: 13" "$out/tail.yaml" || fail "the edit of tail.yaml did not apply"
for path in --exact --fast; do
  line=$(timeout 30 "$bin" coverage "$out/tail.yaml" --time 5 --at 55,130 --radius 10 $path) \
    || fail "coverage of the far-tail speed $path: exit $?"
  /usr/bin/python3 -c "import json, sys; p = json.loads(sys.argv[1])['p']; sys.exit(0 if 0.3 < p < 0.5 else 1)" \
    "$line" || fail "coverage of the far-tail speed $path: $line, expected 0.3 < p < 0.5"
done
timeout 120 "$bin" montecarlo "$out/tail.yaml" --planners grid --initial-conditions 1 --targets 20 \
  --no-plots --out "$out/mc" > "$out/mc.log" 2>&1 || { cat "$out/mc.log"; fail "montecarlo of the far-tail speed"; }
/usr/bin/python3 - "$out/mc/pd_vs_time.csv" <<'PY' || fail "pd_vs_time.csv of the far-tail speed"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["metric"] == "analytic"]
assert all(float(r["mean"]) >= 0 for r in rows), "a sum of probabilities below 0"
assert max(float(r["mean"]) for r in rows) > 0, "P_d = 0 throughout"
PY
echo "ok: no hang, and no silent wrong number"
