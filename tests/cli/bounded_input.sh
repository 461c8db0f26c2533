#!/usr/bin/env bash
# No input makes the program read without bound: a scenario larger than
# limits::kMaxScenarioFileBytes (16 MiB), /dev/zero or a FIFO is refused with exit 2 naming the
# file and the limit after reading at most one byte past it, by every command; a resumed
# journal is read only as far as its valid records go. Before, `validate /dev/zero` read 4 GB
# and ended in std::bad_alloc.
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/hardening_common.sh"
limit="the scenario file is larger than the limit of 16 MiB"
{ cat "$out/s.yaml"; head -c $((16 * 1024 * 1024)) /dev/zero | tr '\0' '#'; } > "$out/big.yaml"
expect 2 "^error: /dev/zero: $limit" -- "$bin" validate /dev/zero
expect 2 "^error: $out/big.yaml: $limit" -- "$bin" validate "$out/big.yaml"
for cmd in run plan figure montecarlo; do
  expect 2 "^error: /dev/zero: $limit" -- "$bin" $cmd /dev/zero --out "$out/o"
  expect 2 "^error: $out/big.yaml: $limit" -- "$bin" $cmd "$out/big.yaml" --out "$out/o"
done
expect 2 "^error: /dev/zero: $limit" -- "$bin" coverage /dev/zero --time 1 --at 1,1 --radius 1
mkfifo "$out/fifo"
(head -c $((64 * 1024 * 1024)) /dev/zero > "$out/fifo" 2> /dev/null &)
expect 2 "^error: $out/fifo: $limit" -- "$bin" validate "$out/fifo"
[ ! -e "$out/o" ] || fail "a refused input wrote output"
# A journal whose valid records end in 64 GiB of zeros (a sparse file: no disk used) resumes.
mc=(montecarlo "$out/s.yaml" --planners grid --initial-conditions 2 --targets 5 --no-plots
    --out "$out/mc")
"$bin" "${mc[@]}" --conditions 0 > /dev/null 2>&1 || fail "montecarlo"
size=$(stat -c %s "$out/mc/journal.tcmj")
truncate -s $((size + (64 << 30))) "$out/mc/journal.tcmj"
expect 2 "different run" -- "$bin" "${mc[@]}" --resume  # --conditions differs: read, compared
expect 0 "note: dropped 68719476736 bytes" -- "$bin" "${mc[@]}" --conditions 0 --resume
[ "$(stat -c %s "$out/mc/journal.tcmj")" -eq "$size" ] || fail "the torn tail was not cut"
echo "ok: inputs are read within their limits"
