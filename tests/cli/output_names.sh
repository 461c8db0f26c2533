#!/usr/bin/env bash
# Output safety (docs/hardening.md, "Output safety"): the scenario name never steers a path.
# Default folders stay directly under out/ (every byte outside [A-Za-z0-9._-] becomes '_', no
# leading '.', at most 128 bytes of the name; ordinary names unchanged), and the name or the
# scenario path never breaks the gnuplot scripts or report.md's command line.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
. "$(dirname "$0")/fast_scenario.sh"
long=$(printf 'x%.0s' $(seq 1 300))
short=$(printf 'x%.0s' $(seq 1 128))
# default NAME_LINE EXPECTED ARGS...: in a fresh working directory three levels down, the
# command writes exactly out/EXPECTED and nothing else anywhere under $out.
n=0
default() {
  local line=$1 expected=$2
  shift 2
  n=$((n + 1))
  local work="$out/w$n/a/b"
  mkdir -p "$work"
  fast_scenario "$scenario" "$work/s.yaml" "$line"
  (cd "$work" && "$bin" "$1" s.yaml "${@:2}") > /dev/null 2> "$out/stderr" ||
    { cat "$out/stderr"; fail "$line: $1 failed"; }
  local made
  made=$(cd "$out/w$n" && find . -mindepth 1 ! -path ./a ! -path ./a/b ! -path ./a/b/s.yaml \
    ! -path "./a/b/out/$expected" ! -path "./a/b/out/$expected/*" ! -path ./a/b/out)
  [ -z "$made" ] || fail "$line ($1): wrote outside out/$expected: $made"
  [ -d "$work/out/$expected" ] || fail "$line ($1): no folder out/$expected: $(ls "$work/out")"
}
default 'name: paper_fig5' paper_fig5_grid_seed1 run
default 'name: "../../escape"' ___.._escape_grid_seed1 run
default 'name: "/tmp/trackcover_escape_absolute"' _tmp_trackcover_escape_absolute_grid_seed1 run
[ ! -e /tmp/trackcover_escape_absolute_grid_seed1 ] || fail "an absolute name wrote to /tmp"
default 'name: ".hidden"' _hidden_grid_seed1 run
default 'name: ".."' ___grid_seed1 run
default 'name: "a b*c?\\d\t"' a_b_c__d__grid_seed1 run
default 'name: "été"' __t___grid_seed1 run
default "name: $long" "${short}_grid_seed1" run
default 'name: "../../escape"' plan____.._escape_grid_seed1 plan
default 'name: "../../escape"' ___.._escape_grid_seed1_figures figure
default 'name: "../../escape"' ___.._escape_montecarlo montecarlo --planners grid \
  --initial-conditions 1 --targets 5 --no-plots
default "name: $long" "${short}_montecarlo" montecarlo --planners grid --initial-conditions 1 \
  --targets 5 --no-plots

# A name with a newline, quotes and a backslash reaches gnuplot's titles and report.md's
# heading as one line; a scenario path with a space and a quote is quoted in report.md's
# command, which reads back (shlex) to the same words.
mkdir -p "$out/mc"
yaml="$out/mc/my scen's.yaml"
fast_scenario "$scenario" "$yaml" 'name: "two\nlines '"'"'q'"'"' \"d\" back\\slash"'
"$bin" montecarlo "$yaml" --planners grid --initial-conditions 2 --targets 5 --out "$out/mc/r" \
  > /dev/null 2> "$out/stderr" || { cat "$out/stderr"; fail "montecarlo with an odd name"; }
[ -s "$out/mc/r/fig8.png" ] && [ -s "$out/mc/r/fig7.png" ] || fail "no plots"
[ "$(head -1 "$out/mc/r/report.md")" = \
  "# Monte-Carlo evaluation: two lines 'q' \"d\" back\\slash" ] ||
  fail "report.md heading: $(head -2 "$out/mc/r/report.md")"
"$py" - "$out/mc/r/report.md" "$yaml" << 'EOF' || fail "report.md's command line"
import shlex, sys
text = open(sys.argv[1], encoding="utf-8").read()
command = text.split("```sh\n", 1)[1].split("\n", 1)[0]
words = shlex.split(command)
assert words[:3] == ["trackcover", "montecarlo", sys.argv[2]], words
EOF
# Ordinary paths are written as they were.
cp "$yaml" "$out/mc/plain.yaml"
(cd "$out/mc" && "$bin" montecarlo plain.yaml --planners grid --initial-conditions 2 \
  --targets 5 --no-plots --out r2 --conditions 0-1) > /dev/null || fail "montecarlo plain"
grep -qx 'trackcover montecarlo plain.yaml --planners grid --initial-conditions 2 --targets 5 --seed 1 --conditions 0-1' \
  "$out/mc/r2/report.md" || fail "an ordinary command line changed: $(grep montecarlo "$out/mc/r2/report.md")"
echo "ok: default folders stay under out/; names and paths never break a script or a command"
