#!/usr/bin/env bash
# Output safety (docs/hardening.md, "Output safety"): every JSON output is valid JSON (strict
# UTF-8, control characters escaped) whatever bytes the scenario name holds: invalid UTF-8
# becomes U+FFFD, one per maximal invalid subsequence (as Python's errors="replace"), and a
# name that is valid UTF-8 reads back exactly.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
. "$(dirname "$0")/fast_scenario.sh"
# check_json FILE... : each parses with Python's json module, strictly, and its "scenario" is
# the expected name (the Python expression in $expected).
check_json() {
  "$py" - "$expected" "$@" << 'EOF'
import json, sys
expected = eval(sys.argv[1])
for path in sys.argv[2:]:
    raw = open(path, "rb").read()
    text = raw.decode("utf-8")  # strict: raises on any invalid byte
    value = json.loads(text)
    assert value["scenario"] == expected, (path, value["scenario"], expected)
EOF
}
# The name's bytes after YAML: raw invalid bytes (a lone 0xff and 0xfe, an overlong '/', a
# UTF-16 surrogate, a sequence cut short), quotes, a backslash, control characters and DEL.
bad_line=$(printf 'name: "bad\xff\xfe ov\xc0\xaf sur\xed\xa0\x80 \\"q\\" back\\\\ ctl\\x01\\x1f\\t\\n\\x7f cut\xe2\x82"')
bad_bytes='b"bad\xff\xfe ov\xc0\xaf sur\xed\xa0\x80 \"q\" back\\ ctl\x01\x1f\t\n\x7f cut\xe2\x82"'
good_line='name: "Fig. 5 — été ∑ 🙂 \"q\" \\ \t"'
good_text='"Fig. 5 \u2014 \u00e9t\u00e9 \u2211 \U0001f642 \"q\" \\ \t"'
for which in bad good; do
  line_var=${which}_line
  fast_scenario "$scenario" "$out/$which.yaml" "${!line_var}"
  if [ "$which" = bad ]; then
    expected="$bad_bytes.decode('utf-8', 'replace')"
  else
    expected=$good_text
  fi
  "$bin" run "$out/$which.yaml" --out "$out/$which-run" > /dev/null 2> "$out/stderr" ||
    { cat "$out/stderr"; fail "$which: run"; }
  "$bin" plan "$out/$which.yaml" --out "$out/$which-plan" > /dev/null 2> "$out/stderr" ||
    { cat "$out/stderr"; fail "$which: plan"; }
  "$bin" montecarlo "$out/$which.yaml" --planners grid --initial-conditions 2 --targets 5 \
    --out "$out/$which-mc" > /dev/null 2> "$out/stderr" ||
    { cat "$out/stderr"; fail "$which: montecarlo"; }
  check_json "$out/$which-run/summary.json" "$out/$which-plan/plan.json" \
    "$out/$which-mc/summary.json" || fail "$which: a JSON output is not valid"
  # The other text outputs the name reaches are valid UTF-8 too.
  "$py" -c 'import sys; [open(p, "rb").read().decode("utf-8") for p in sys.argv[1:]]' \
    "$out/$which-mc/report.md" "$out/$which-mc/plots/fig8.gp" "$out/$which-mc/plots/fig7.gp" ||
    fail "$which: report.md or a gnuplot script is not UTF-8"
done
echo "ok: every JSON output parses, whatever the name's bytes; valid UTF-8 names round-trip"
