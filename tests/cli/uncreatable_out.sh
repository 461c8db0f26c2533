#!/usr/bin/env bash
# An output folder that cannot be made is refused up front with exit 2 naming the option,
# for every command and for the default folder too: a name longer than NAME_MAX, a path
# longer than PATH_MAX, a place whose file system takes no new directory (/proc, even for
# root). Before, each exited 1 ("internal error") once the work was done.
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/hardening_common.sh"
long=$(printf 'a%.0s' $(seq 1 300))
deep=$out; for i in $(seq 1 20); do deep="$deep/$(printf 'b%.0s' $(seq 1 250))"; done
for cmd in run plan figure montecarlo; do
  args=("$bin" "$cmd" "$out/s.yaml" --planner grid)
  [ "$cmd" = montecarlo ] && args=("$bin" montecarlo "$out/s.yaml" --planners grid \
    --initial-conditions 1 --targets 5 --no-plots)
  expect 2 "^error: --out /proc/x: /proc does not take a new directory" -- "${args[@]}" --out /proc/x
  expect 2 "^error: --out .*: the name 'a{40}\.\.\.' is 300 bytes, more than the 255" \
    -- "${args[@]}" --out "$out/new/$long"
  expect 2 "^error: --out .*: the path is [0-9]+ bytes long.*more than the system's limit" \
    -- "${args[@]}" --out "$deep"
  # The default folder (out/NAME_...) under a working directory that takes none.
  (cd /proc && expect 2 "^error: --out out/.*: /proc does not take a new directory" \
    -- "${args[@]}") || exit 1
  [ -z "$(ls -A "$out" | grep -v -e '^s.yaml$' -e '^stdout$' -e '^stderr$')" ] ||
    { ls -A "$out"; fail "$cmd: a refused run left something behind"; }
done
# The video's file and the frames' folder, with room for their temporary names.
expect 2 "^error: --video .*: the name .* more than the 255" \
  -- "$bin" run "$out/s.yaml" --out "$out/r" --video "$out/$(printf 'v%.0s' $(seq 1 240)).mp4"
expect 2 "^error: --frames .*: the name .* with its temporary name's additions" \
  -- "$bin" run "$out/s.yaml" --out "$out/r" --frames "$out/$(printf 'f%.0s' $(seq 1 240))"
expect 2 "^error: --frames /proc/f: /proc does not take a new directory" \
  -- "$bin" run "$out/s.yaml" --out "$out/r" --frames /proc/f
[ ! -e "$out/r" ] || fail "a refused render wrote the record"
echo "ok: folders that cannot be made are refused up front, naming the option"
