# Helpers for the up-front refusal tests (sourced): bin, scenario and out are set by the caller.
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# A fast scenario: paper_fig5 over 2 s with 4 sensors.
sed 's/^horizon:.*/horizon: {t0: 0, tf: 2}/; s/count: 20 /count: 4 /' "$scenario" |
  awk '/^  intervals:/ { print; print "    - start: 0\n      end: 2\n      heading: {distribution: uniform, low: -pi/3, high: -pi/6}\n      speed: {distribution: uniform, low: 13, high: 16}"; skip = 1; next }
       skip && /^sensors:/ { skip = 0 } !skip' > "$out/s.yaml"
"$bin" validate "$out/s.yaml" > /dev/null || fail "test scenario"
# expect CODE PATTERN -- ARGS...: the exit code within 60 s and an extended regex on stderr.
expect() {
  local code=$1 pattern=$2; shift 3
  timeout 60 "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  [ "$got" -eq "$code" ] || { cat "$out/stderr"; fail "exit $got, expected $code: $*"; }
  grep -qE -- "$pattern" "$out/stderr" || { cat "$out/stderr"; fail "stderr lacks '$pattern': $*"; }
}
