#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine (as root): install the packages named in
# tools/apt-packages.txt, configure and build into build/, then either run the main job on the
# default scenario (`main`) or the whole test suite through ctest (`test`).
set -euo pipefail
mode="${1:-main}"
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
echo "== configuring (warnings as errors: $werror)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTRACKCOVER_WERROR="$werror" >/dev/null
echo "== building with $jobs jobs"
cmake --build build -j "$jobs"

case "$mode" in
  main)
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
    echo "== test suite"
    ctest --test-dir build --output-on-failure -j "$jobs"
    ;;
  build) ;;
  *)
    echo "usage: tools/setup.sh [main|test|build]" >&2
    exit 2
    ;;
esac
