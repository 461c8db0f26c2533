#!/usr/bin/env bash
# Numerical edges (docs/hardening.md, "Numerical edges"): each either is refused with exit 2 and
# a message naming file, line and key, or runs to a correct degenerate result, with no NaN or
# infinity in any output file.
set -uo pipefail
bin=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# A 100 m square, a 10 s horizon in two intervals, 4 sensors of r = 5 m.
cat > "$out/base.yaml" <<'YAML'
name: edge
seed: 1
region: {x_min: 0, x_max: 100, y_min: 0, y_max: 100}
horizon: {t0: 0, tf: 10}
time_step: 0.1
target:
  initial_position:
    mean: [20, 50]
    covariance: [[4, 0], [0, 4]]
  intervals:
    - start: 0
      end: 5
      heading: {distribution: uniform, low: -0.2, high: 0.2}
      speed: {distribution: uniform, low: 2, high: 4}
    - start: 5
      end: 10
      heading: {distribution: uniform, low: 0.1, high: 0.5}
      speed: {distribution: uniform, low: 2, high: 4}
sensors:
  - count: 4
    fov_radius: 5
    dynamics: {model: single_integrator, max_speed: 5}
    initial_positions: uniform
planner:
  name: grid
YAML
edit() { sed "$2" "$out/base.yaml" > "$out/$1.yaml"; }
# run, plan and montecarlo on one scenario succeed and writes finite numbers only.
runs_clean() {  # runs_clean NAME
  local s=$out/$1.yaml
  "$bin" run "$s" --out "$out/$1_run" --targets 5 > /dev/null 2>&1 || fail "$1: run"
  "$bin" plan "$s" --planner potential --out "$out/$1_plan" > /dev/null 2>&1 || fail "$1: plan"
  "$bin" montecarlo "$s" --planners grid,potential --initial-conditions 2 --targets 20 \
    --threads 1 --no-plots --out "$out/$1_mc" > /dev/null 2>&1 || fail "$1: montecarlo"
  if grep -qiE 'nan|inf' "$out/$1"_run/* "$out/$1"_plan/* "$out/$1"_mc/*.csv \
    "$out/$1"_mc/*.json; then fail "$1: non-finite value in an output"; fi
}
pd() {  # pd NAME T X,Y R [--exact]: P_d printed by `coverage`
  "$bin" coverage "$out/$1.yaml" --time "$2" --at "$3" --radius "$4" ${5:-} |
    sed 's/.*"p": \([^,]*\),.*/\1/'
}
near() { awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN { d = a - b; exit !(d <= tol && -d <= tol) }'; }
refused() {  # refused NAME PATTERN: validate exits 2 naming file:line and the key
  "$bin" validate "$out/$1.yaml" > /dev/null 2> "$out/stderr"; local got=$?
  [ "$got" -eq 2 ] || fail "$1: exit $got, expected 2"
  grep -qE -- "$1.yaml:[0-9]+:[0-9]+: $2" "$out/stderr" || { cat "$out/stderr"; fail "$1: message"; }
}

# Zero-width supports (uniform low == high, truncated normal low == high): a point-mass
# heading or speed is a valid model, the target moves deterministically from a Gaussian start.
edit zero_width 's/low: -0.2, high: 0.2/low: 0, high: 0/; s/speed: {distribution: uniform, low: 2, high: 4}/speed: {distribution: truncated_normal, mean: 3, sd: 1, low: 3, high: 3}/'
runs_clean zero_width
# x1 ~ N([20, 50], 4 I) moved by exactly (3 t, 0): at t = 5 the pdf is centred at (35, 50),
# and a disk of r = 5 there holds 1 - exp(-r^2 / (2 sigma^2)) = 1 - exp(-25 / 8).
want=$(awk 'BEGIN { printf "%.6f", 1 - exp(-25 / 8) }')
near "$(pd zero_width 5 35,50 5 --exact)" "$want" 2e-3 || fail "zero_width: P_d at the moved mean"
# Zero covariance: no density to put on a grid; refused, the key named.
edit zero_cov 's/\[\[4, 0\], \[0, 4\]\]/[[0, 0], [0, 0]]/'
refused zero_cov "target.initial_position.covariance: must be positive definite"

# Speed 0 in every interval: the target stays at x1; P_d is the Gaussian disk mass at all t.
edit speed0 's/low: 2, high: 4}/low: 0, high: 0}/'
runs_clean speed0
near "$(pd speed0 0 20,50 5 --exact)" "$want" 2e-3 || fail "speed0: P_d at t = 0"
near "$(pd speed0 10 20,50 5 --exact)" "$want" 2e-3 || fail "speed0: P_d at t = 10"
near "$(pd speed0 10 20,50 5 --fast)" "$want" 5e-3 || fail "speed0: fast P_d at t = 10"

# FoV radius larger than the region: every sensor sees every track, so P_d = 1 for each and
# J = n (eq. 15 sums the overlapping disks; the separation constraint cannot hold).
edit big_fov 's/fov_radius: 5/fov_radius: 500/'
runs_clean big_fov
near "$(pd big_fov 7 50,50 500)" 1 1e-6 || fail "big_fov: P_d"
grep -qE '"objective": (4|3\.99999[0-9]*),' "$out/big_fov_plan/plan.json" || fail "big_fov: J != n"
# Larger still, the automatic margin (4 r) makes the belief grid too big: refused, naming
# what to change.
edit huge_fov 's/fov_radius: 5/fov_radius: 5000/'
refused huge_fov "region: the belief grid would have .* coverage.cell_size"

# All sensors at one point: their hulls would overlap, and Box2D would push them apart at the
# first step, so the start would not be the one asked for: refused at the second position.
edit one_point 's/initial_positions: uniform/initial_positions: [[50, 50], [50, 50], [50, 50], [50, 50]]/'
refused one_point "sensors\[0\].initial_positions\[1\]: the hull at \(50, 50\) overlaps"

# A target that leaves the region at once (40-60 m/s from 2 m inside the edge): a valid
# mission whose tracks are never seen; P_d and J are 0, with no NaN from the empty beliefs.
edit leaves 's/mean: \[20, 50\]/mean: [98, 50]/; s/low: 2, high: 4}/low: 40, high: 60}/'
runs_clean leaves
near "$(pd leaves 5 95,50 5 --exact)" 0 1e-12 || fail "leaves: P_d"
grep -q '"first_detection_time": null' "$out/leaves_run/summary.json" || fail "leaves: detected"
[ "$(wc -l < "$out/leaves_run/detections.csv")" -eq 1 ] || fail "leaves: detection rows"
grep -q '"objective": 0,' "$out/leaves_plan/plan.json" || fail "leaves: J != 0"

# Tf = T0 + dt (K = 1): one step; every table has K + 1 = 2 snapshots.
edit k1 's/tf: 10}/tf: 0.1}/; s/end: 5$/end: 0.05/; s/start: 5$/start: 0.05/; s/end: 10$/end: 0.1/'
runs_clean k1
[ "$(($(wc -l < "$out/k1_run/trajectories.csv") - 1))" -eq 8 ] || fail "k1: trajectory rows"
[ "$(($(wc -l < "$out/k1_run/controls.csv") - 1))" -eq 4 ] || fail "k1: control rows"
grep -q '"K": 1,' "$out/k1_plan/plan.json" || fail "k1: K"
# A video with no frame over so short a horizon is refused, not written empty.
"$bin" run "$out/k1.yaml" --out "$out/k1_video" --frames "$out/k1_frames" --fps 5 \
  > /dev/null 2> "$out/stderr" && fail "k1: a video without frames was accepted"
grep -q "gives no frame" "$out/stderr" || { cat "$out/stderr"; fail "k1: frame message"; }
[ ! -e "$out/k1_video" ] && [ ! -e "$out/k1_frames" ] || fail "k1: a refused run wrote"
echo "ok: numerical edges refused with their key or run to finite, correct results"
