#!/usr/bin/env bash
# `mpirun -np 2 trackcover montecarlo` splits the conditions over two ranks and gathers the
# outputs on rank 0, byte-identical to the threaded run; plain runs never start MPI.
set -euo pipefail
bin=$1 scenario=$2 out=$3 mpirun=$4
source "$(dirname "$0")/montecarlo_common.sh"
rm -rf "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
# Under LeakSanitizer, unwind allocation stacks fully: Open MPI's own leaks then show the Open
# MPI library that tools/sanitizers/lsan.supp names (the fast unwinder stops inside its plugins).
[ -z "${TRACKCOVER_SANITIZED:-}" ] || export ASAN_OPTIONS="${ASAN_OPTIONS:-}:fast_unwind_on_malloc=0"
args=(montecarlo "$scenario" --planners grid,random --initial-conditions 7 --targets 400 --seed 9)
"$bin" "${args[@]}" --threads 2 --out "$out/threads" > /dev/null
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$bin" "${args[@]}" --threads 1 \
  --out "$out/mpi" > /dev/null
same_outputs "$out/threads" "$out/mpi"
grep -q '"ranks": 2' "$out/mpi/summary.json"
# A refused run stops every rank with exit 2 (the directory now holds files).
status=0
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$bin" "${args[@]}" --out "$out/mpi" \
  > /dev/null 2>&1 || status=$?
[ $status -ne 0 ] || { echo "a refused MPI run succeeded"; exit 1; }
echo "ok: mpirun -np 2 matches the threaded run"
