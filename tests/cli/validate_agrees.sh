#!/usr/bin/env bash
# `validate` refuses what the commands that plan and fly refuse, with the same exit code 2 and
# the same message at FILE:LINE:COL: KEY: they all call one up-front check
# (planners/preflight.hpp). Before, validate said ok to each of these.
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/hardening_common.sh"
s=$out/s.yaml
# name EDIT-COMMAND COMMANDS...: the edited scenario, refused alike by every command listed.
agree() {
  local name=$1 edit=$2; shift 2
  bash -c "$edit" > "$out/$name.yaml" || fail "$name: edit"
  local first="" cmd
  for cmd in validate "$@"; do
    local args=("$bin" "$cmd" "$out/$name.yaml")
    case $cmd in
      run|plan|figure) args+=(--out "$out/o_$cmd") ;;
      montecarlo) args=("$bin" montecarlo "$out/$name.yaml" --initial-conditions 1 --targets 5
                        --threads 1 --no-plots --out "$out/o_$cmd"
                        --planners "$(sed -n '/^planner:/,$ s/^  name: //p' "$out/$name.yaml")") ;;
    esac
    timeout 60 "${args[@]}" > /dev/null 2> "$out/stderr"; local got=$?
    [ "$got" -eq 2 ] || { cat "$out/stderr"; fail "$name: $cmd exited $got, expected 2"; }
    local line; line=$(head -n 1 "$out/stderr")
    local re="^error: $out/$name.yaml:[0-9]+:[0-9]+: [][a-z_.0-9]+: "
    [[ $line =~ $re ]] ||
      fail "$name: $cmd: no FILE:LINE:COL: KEY in '$line'"
    if [ -z "$first" ]; then first=$line; else
      [ "$line" = "$first" ] || fail "$name: $cmd said '$line', validate '$first'"
    fi
    [ ! -e "$out/o_$cmd" ] || fail "$name: $cmd wrote output"
  done
}
all=(run plan figure montecarlo)
# A hull too large for uniform starts in the region, whatever the seed.
agree hull_region "sed 's/hull_radius: 0.5/hull_radius: 300/' '$s'" "${all[@]}"
# A 1 x 1 m region with the default 0.5 m hull.
agree tiny_region "sed 's/^region:.*/region: {x_min: 0, x_max: 1, y_min: 0, y_max: 1}/; /hull_radius/d' '$s'" "${all[@]}"
# Uniform starts the scenario's seed cannot place (20 hulls of 100 m in 600 x 450 m).
agree crowded "sed 's/hull_radius: 0.5/hull_radius: 100/' '$scenario'" "${all[@]}"
# vim's and direct's planner steps must divide the world's (K = 20 here).
agree vim_steps "sed 's/^  name: grid/  name: vim\n  params: {steps: 7}/' '$s'" "${all[@]}"
agree direct_steps "sed 's/^  name: grid/  name: direct\n  params: {steps: 7}/' '$s'" "${all[@]}"
# A parameter out of its range.
agree control_weight "sed 's/^  name: grid/  name: grid\n  params: {control_weight: 0}/' '$s'" "${all[@]}"
# The world-step marginals of 50000 steps pass the memory limit: plan and montecarlo build
# them whatever the planner (run and figure with grid need none, and fly it).
agree marginals "sed 's/^time_step: 0.1/time_step: 0.001/' '$scenario'" plan montecarlo
# ... and so do vim's, for run and figure as well.
agree vim_marginals "sed 's/^time_step: 0.1/time_step: 0.001/; s/^  name: grid/  name: vim\n  params: {steps: 100}/' '$scenario'" "${all[@]}"
echo "ok: validate refuses what run, plan, figure and montecarlo refuse, with the same message"
