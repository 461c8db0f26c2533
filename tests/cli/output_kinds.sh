#!/usr/bin/env bash
# Every path a command will write is checked up front for its kind and refused with exit 2
# before any work: a directory where a file goes (journal.tcmj on --resume, summary.json and
# its kin under --force, a file where plots/ goes), and one path for two outputs (--video and
# --frames, --video or --frames on --out or one of its files). Before, these failed after the
# work ("internal error", ffmpeg at frame 14).
set -uo pipefail
bin=$1 scenario=$2 out=$3
source "$(dirname "$0")/hardening_common.sh"
s=$out/s.yaml
mc=(montecarlo "$s" --planners grid --initial-conditions 2 --targets 5 --no-plots)
# --resume where the journal is a directory.
"$bin" "${mc[@]}" --out "$out/mc" > /dev/null || fail "montecarlo"
rm "$out/mc/journal.tcmj" && mkdir "$out/mc/journal.tcmj"
expect 2 "^error: --resume: .*journal.tcmj is not a regular file" -- "$bin" "${mc[@]}" --out "$out/mc" --resume
expect 2 "journal.tcmj is a directory where the command writes a file" -- "$bin" "${mc[@]}" --out "$out/mc" --force
[ -d "$out/mc/journal.tcmj" ] && [ -s "$out/mc/summary.json" ] || fail "a refused run touched its folder"
# A directory where a file goes, under --force, for each command's folder.
kinds() {  # kinds FILE -- ARGS...: FILE (under --out DIR) made a directory, then refused
  local file=$1; shift 2
  rm -rf "$out/k"; mkdir -p "$out/k/$file"
  expect 2 "^error: --out $out/k: $out/k/$file is a directory where the command writes a file" \
    -- "$@" --out "$out/k" --force
  [ "$(cd "$out/k" && find . | sort | tr '\n' ' ')" = "$(cd "$out/k" && printf '. '; \
    p=.; for part in $(echo "$file" | tr / ' '); do p=$p/$part; printf '%s ' "$p"; done)" ] ||
    { find "$out/k"; fail "a refused command wrote into $out/k: $*"; }
}
kinds summary.json -- "$bin" run "$s"
kinds contacts.csv -- "$bin" run "$s"
kinds plan.json -- "$bin" plan "$s"
kinds controls.png -- "$bin" figure "$s" --planner grid
kinds report.md -- "$bin" "${mc[@]}"
kinds plots/fig7.gp -- "$bin" "${mc[@]}"
rm -rf "$out/k"; mkdir -p "$out/k"; echo x > "$out/k/plots"
expect 2 "$out/k/plots is not a directory, and the command writes into it" -- "$bin" "${mc[@]}" --out "$out/k" --force
# One path for two outputs.
expect 2 "^error: --video $out/p is the --frames directory" \
  -- "$bin" run "$s" --out "$out/r" --video "$out/p" --frames "$out/p"
expect 2 "^error: --video $out/r/summary.json is --out's summary.json" \
  -- "$bin" run "$s" --out "$out/r" --video "$out/r/summary.json"
expect 2 "^error: --frames $out/r is the --out directory" -- "$bin" run "$s" --out "$out/r" --frames "$out/r"
expect 2 "^error: --frames $out/r/target.csv is --out's target.csv" \
  -- "$bin" run "$s" --out "$out/r" --frames "$out/r/target.csv"
expect 2 "^error: --video $out/./r is the --out directory" -- "$bin" run "$s" --out "$out/r" --video "$out/./r"
mkdir -p "$out/f"
expect 2 "^error: --video $out/f/frame_1.mp4 is a frame_\* entry of --frames" \
  -- "$bin" run "$s" --out "$out/r" --frames "$out/f" --video "$out/f/frame_1.mp4" --force
[ ! -e "$out/r" ] && [ ! -e "$out/p" ] && [ -z "$(ls -A "$out/f")" ] || fail "a refused render wrote"
echo "ok: each output path is checked for its kind and kept distinct, up front"
