# Sourced by CLI tests: fast_scenario SRC DEST writes paper_fig5 over (0, 2] s with 4 sensors
# (one target interval) to DEST; NAME, if given as a third argument, replaces the scenario name
# (a YAML line, e.g. 'name: "a b"').
fast_scenario() {
  sed 's/^horizon:.*/horizon: {t0: 0, tf: 2}/; s/count: 20 /count: 4 /' "$1" |
    awk '/^  intervals:/ { print; print "    - start: 0\n      end: 2\n      heading: {distribution: uniform, low: -pi/3, high: -pi/6}\n      speed: {distribution: uniform, low: 13, high: 16}"; skip = 1; next }
         skip && /^sensors:/ { skip = 0 } !skip' > "$2.body"
  if [ $# -ge 3 ]; then
    { printf '%s\n' "$3"; grep -v '^name:' "$2.body"; } > "$2"
  else
    cat "$2.body" > "$2"
  fi
  rm -f "$2.body"
}
