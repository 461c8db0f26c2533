#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang into build-fuzz/ and fuzzes both at once,
# one core each, for SECONDS (default 45). Exits 1 if either finds a crash, a sanitizer report,
# a timeout or an oversized allocation; the input that did it is in build-fuzz/artifacts/, and
# belongs in tests/fuzz/corpus/ once fixed (docs/hardening.md). Needs the packages setup.sh installs.
set -euo pipefail
seconds="${1:-45}"
cd "$(dirname "$0")/.."
echo "== configuring build-fuzz/ (clang, libFuzzer + ASan + UBSan)"
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_UNITY_BUILD=ON -DTRACKCOVER_FUZZ=ON -DTRACKCOVER_WERROR="${TRACKCOVER_WERROR:-OFF}" >/dev/null
cmake --build build-fuzz -j "$(nproc)"
# shellcheck source=tools/sanitizers/env.sh
source tools/sanitizers/env.sh
mkdir -p build-fuzz/artifacts

# fuzz NAME SEED_DIR... -- FLAGS...: the first corpus directory is build-fuzz's own (libFuzzer
# adds to it), the seed directories are only read.
fuzz() {
  local name=$1
  shift
  local dirs=()
  while [ "$1" != "--" ]; do
    dirs+=("$1")
    shift
  done
  shift
  mkdir -p "build-fuzz/corpus/$name"
  # -timeout: an input slower than 10 s is a hang. -malloc_limit_mb: no single allocation of a
  # few-KB input may reach 256 MB. -rss_limit_mb: the whole process stays under 2 GB.
  "build-fuzz/bin/fuzz_$name" "build-fuzz/corpus/$name" "${dirs[@]}" "$@" \
    -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=256 -rss_limit_mb=2048 \
    -artifact_prefix="build-fuzz/artifacts/$name-" -print_final_stats=1 \
    > "build-fuzz/fuzz_$name.log" 2>&1
}

echo "== fuzzing the scenario loader and the command line for $seconds s each (in parallel)"
fuzz scenario_loader scenarios tests/fuzz/corpus/loader-crashes -- \
  -dict=tests/fuzz/scenario.dict -max_len=16384 &
loader=$!
fuzz cli tests/fuzz/seeds/cli -- -max_len=1024 &
cli=$!
status=0
for job in "scenario_loader:$loader" "cli:$cli"; do
  name=${job%%:*}
  if wait "${job##*:}"; then
    grep -E '^stat::number_of_executed_units|^Done' "build-fuzz/fuzz_$name.log" | sed "s/^/  $name: /"
  else
    status=1
    echo "== fuzz_$name FAILED; the end of build-fuzz/fuzz_$name.log:"
    tail -n 60 "build-fuzz/fuzz_$name.log"
  fi
done
[ "$status" -eq 0 ] && echo "== fuzzing found nothing"
exit "$status"
