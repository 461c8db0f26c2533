#!/usr/bin/env bash
# Bad input exits 2 with a message that says where, and writes nothing.
set -uo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect CODE PATTERN -- ARGS...
  local code=$1 pattern=$2; shift 3
  "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  [ "$got" -eq "$code" ] || fail "exit $got, expected $code: $*"
  grep -q -- "$pattern" "$out/stderr" || { cat "$out/stderr"; fail "stderr lacks '$pattern': $*"; }
}
sed 's/^time_step:.*/time_step: 0.1\nbogus_key: 3/' "$scenario" > "$out/unknown.yaml"
line=$(grep -n '^bogus_key' "$out/unknown.yaml" | cut -d: -f1)
expect 2 "unknown.yaml:$line:1: bogus_key" -- "$bin" run "$out/unknown.yaml" --out "$out/run1"
[ ! -e "$out/run1" ] || fail "a rejected scenario wrote output"
expect 2 "unknown.yaml:$line" -- "$bin" validate "$out/unknown.yaml"
expect 2 "no-such-file.yaml" -- "$bin" validate "$out/no-such-file.yaml"
# The sensor model, several targets and the belief (issue 20): each refused at its key.
sed 's/^    fov_radius: 5 .*/    fov_radius: 5\n    detection_probability: 1.5/' "$scenario" > "$out/pd.yaml"
line=$(grep -n 'detection_probability' "$out/pd.yaml" | cut -d: -f1)
expect 2 "pd.yaml:$line:28: sensors\[0\].detection_probability: must be a probability in \[0, 1\]" \
  -- "$bin" run "$out/pd.yaml" --out "$out/run_pd"
[ ! -e "$out/run_pd" ] || fail "a rejected scenario wrote output"
sed 's/^    fov_radius: 5 .*/    fov_radius: 5\n    false_alarm_rate: -1/' "$scenario" > "$out/fa.yaml"
line=$(grep -n 'false_alarm_rate' "$out/fa.yaml" | cut -d: -f1)
expect 2 "fa.yaml:$line:23: sensors\[0\].false_alarm_rate: must be >= 0" -- "$bin" validate "$out/fa.yaml"
{ cat "$scenario"; echo "belief: {particles: 100000000}"; } > "$out/particles.yaml"
line=$(grep -n '^belief' "$out/particles.yaml" | cut -d: -f1)
expect 2 "particles.yaml:$line:21: belief.particles: must be at most" -- "$bin" validate "$out/particles.yaml"
sed -e 's/^target:$/targets: []/' -e '/^targets: \[\]/,/^sensors:/{/^targets\|^sensors/!d}' "$scenario" \
  > "$out/no_targets.yaml"
line=$(grep -n '^targets' "$out/no_targets.yaml" | cut -d: -f1)
expect 2 "no_targets.yaml:$line:10: targets: expected a non-empty list of target models" \
  -- "$bin" validate "$out/no_targets.yaml"
expect 2 "unknown planner 'nope'" -- "$bin" run "$scenario" --planner nope --out "$out/run2"
[ ! -e "$out/run2" ] || fail "an unknown planner wrote output"
expect 2 "expected a number" -- "$bin" run "$scenario" --param control_weight=abc --out "$out/run3"
expect 2 "--seed" -- "$bin" run "$scenario" --seed notanumber
expect 2 "" -- "$bin" frobnicate
mkdir -p "$out/full" && echo keep > "$out/full/other.txt"
expect 2 "already holds files" -- "$bin" run "$scenario" --out "$out/full"
[ "$(ls "$out/full")" = "other.txt" ] || fail "a refused run touched another run's directory"
"$bin" --help > /dev/null || fail "--help"
"$bin" run --help > /dev/null || fail "run --help"
echo "ok: bad input rejected with exit 2 and nothing written"
