# Helpers for the montecarlo CLI tests (sourced).
# Everything `trackcover montecarlo` promises to reproduce: every output but the journal, and
# summary.json up to its timing values.
same_outputs() {
  local a=$1 b=$2 f
  for f in pd_vs_time.csv per_condition.csv detections.csv report.md fig8.png fig7.png \
           plots/fig8.csv plots/fig8.gp plots/fig7.csv plots/fig7.gp; do
    cmp "$a/$f" "$b/$f" || { echo "differs: $f"; return 1; }
  done
  # The open/closed figure, when the run has a closed-loop planner (the file lists agree below).
  for f in fig_loop.png plots/fig_loop.csv plots/fig_loop.gp; do
    [ ! -e "$a/$f" ] || cmp "$a/$f" "$b/$f" || { echo "differs: $f"; return 1; }
  done
  diff <(strip_timing "$a/summary.json") <(strip_timing "$b/summary.json") ||
    { echo "differs: summary.json"; return 1; }
  # No leftovers (temporaries of an interrupted output phase) on either side.
  diff <(cd "$a" && find . -type f ! -name journal.tcmj | sort) \
       <(cd "$b" && find . -type f ! -name journal.tcmj | sort) ||
    { echo "differs: the file lists"; return 1; }
}
strip_timing() { grep -v '"timing"' "$1" | sed -E 's/("[a-z_]*seconds[a-z_]*": )[^,}]+/\1T/g'; }
# Whole records in a journal (the frame magic; a payload holding it by chance is ~2^-32 likely).
records() { if [ -f "$1/journal.tcmj" ]; then grep -a -o TCMJ "$1/journal.tcmj" | wc -l; else echo 0; fi; }
# Waits until the journal in $1 holds $2 records while process $3 runs; fails if it exits first.
wait_records() {
  local i
  for i in $(seq 1 1500); do
    [ "$(records "$1")" -ge "$2" ] && return 0
    kill -0 "$3" 2> /dev/null || { echo "the run ended before $2 records"; return 1; }
    sleep 0.02
  done
  echo "timed out waiting for $2 records"
  return 1
}
# Under the sanitizers (TRACKCOVER_SANITIZED, set by tools/sanitizers/env.sh) the belief
# precomputation every run starts with is ~7x slower; 4 m grid cells instead of the scenario's
# own (1 m for paper_fig5; 2 m cells would still be convolved at 2 m) make it ~7x cheaper and
# change none of the properties these tests check (reproducible bytes, resume, refusals).
if [ -n "${TRACKCOVER_SANITIZED:-}" ]; then
  coarse="$out.sanitized.yaml"
  { cat "$scenario"; echo "coverage: {cell_size: 4}"; } > "$coarse"
  scenario=$coarse
fi
