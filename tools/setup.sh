#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine (as root): install the packages named in
# tools/apt-packages.txt, configure and build into build/, then either run the main job on the
# default scenario (`main`) or the whole test suite through ctest (`test`). `test` then runs the
# suite again in build-asan/ under AddressSanitizer + UBSan and fuzzes each libFuzzer target
# briefly (tools/fuzz.sh); `asan` and `fuzz [SECONDS]` run just those (docs/hardening.md).
set -euo pipefail
mode="${1:-main}"
case "$mode" in
  main | test | build | asan | fuzz) ;;
  *)
    echo "usage: tools/setup.sh [main|test|build|asan|fuzz [SECONDS]]" >&2
    exit 2
    ;;
esac
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

packages=$(grep -Ev '^\s*(#|$)' tools/apt-packages.txt | tr '\n' ' ')
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "== installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi

werror=OFF
[ -n "${CI:-}" ] && werror=ON
jobs=$(nproc)
started=$SECONDS
phase() { echo "== $1 (at $((SECONDS - started)) s)"; }

# Unity builds (CMake batches of 8 sources per compiler run) halve a clean build on 2 cores;
# configure a build directory with -DCMAKE_UNITY_BUILD=OFF for quick incremental edits.
release_build() {
  phase "configuring build/ (Release; warnings as errors: $werror)"
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
    -DTRACKCOVER_WERROR="$werror" >/dev/null
  phase "building build/ with $jobs jobs"
  cmake --build build -j "$jobs"
  link_python_package
}

# `import trackcover` from any folder: a .pth file in Debian's python3 site directory names
# build/python, where the build puts the package (python/CMakeLists.txt).
link_python_package() {
  local site
  site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
  mkdir -p "$site"
  echo "$root/build/python" > "$site/trackcover.pth"
}

# The whole ctest suite again, every target built with ASan + UBSan; any report fails its test.
# -O1 -g1 (line tables: file:line in every report) keep the build and the slow tests affordable
# on 2 cores; no benchmarks.
asan_tests() {
  phase "configuring build-asan/ (AddressSanitizer + UndefinedBehaviorSanitizer)"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_UNITY_BUILD=ON -DTRACKCOVER_SANITIZE=ON -DTRACKCOVER_BUILD_BENCHMARKS=OFF \
    -DTRACKCOVER_BUILD_PYTHON=OFF -DTRACKCOVER_WERROR="$werror" >/dev/null
  phase "building build-asan/ with $jobs jobs"
  cmake --build build-asan -j "$jobs"
  phase "test suite under ASan + UBSan"
  # shellcheck source=tools/sanitizers/env.sh
  source tools/sanitizers/env.sh
  TRACKCOVER_SANITIZED=1 ctest --test-dir build-asan --output-on-failure -j "$jobs"
}

case "$mode" in
  main)
    release_build
    # The paper reproduction (Section V, Fig. 7-8): the paper's five planners from the paper's
    # N = 100 random initial conditions, 1000 sampled tracks each, in a few minutes on 2 cores.
    echo "== main job: Monte-Carlo evaluation of the paper's planners (Section V)"
    build/bin/trackcover montecarlo scenarios/paper_fig5.yaml \
      --planners vim,potential,greedy,grid,random --initial-conditions 100 --targets 1000 \
      --out out/paper_fig5/montecarlo --force
    echo "== main job: video of the VIM mission"
    build/bin/trackcover run scenarios/paper_fig5.yaml --planner vim --out out/paper_fig5/vim_mission \
      --video out/paper_fig5/vim_mission.mp4 --force
    ;;
  test)
    release_build
    phase "test suite (Release)"
    ctest --test-dir build --output-on-failure -j "$jobs"
    asan_tests
    phase "fuzzing"
    TRACKCOVER_WERROR="$werror" bash tools/fuzz.sh 45
    phase "all passed"
    ;;
  asan) asan_tests ;;
  fuzz) TRACKCOVER_WERROR="$werror" bash tools/fuzz.sh "${2:-45}" ;;
  build) release_build ;;
esac
