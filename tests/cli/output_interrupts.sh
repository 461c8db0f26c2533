#!/usr/bin/env bash
# Output safety (docs/hardening.md, "Output safety"): every temporary a run makes (FILE.tmp.PID,
# .NAME.partial-PID beside an MP4 or a frames folder) is removed by the next run into the same
# place once its process is gone (any with --force); SIGINT/SIGTERM remove the process's own
# temporaries and end it with 130/143; a folder a run made and could not fill (a full disk) is
# removed again.
set -uo pipefail
set -m  # background jobs in their own process groups, with SIGINT not ignored
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
. "$(dirname "$0")/fast_scenario.sh"
fast_scenario "$scenario" "$out/s.yaml"
"$bin" validate "$out/s.yaml" > /dev/null || fail "test scenario"
# 400 frames of 320x240 (about 2 s of rendering): long enough to be stopped part-way.
render=(--fps 200 --size 320x240)
leftovers() { find "$out" \( -name '*.tmp.*' -o -name '*.partial-*' -o -name '*.part' \) -print; }
no_leftovers() {
  local l
  l=$(leftovers)
  [ -z "$l" ] || fail "$1: temporaries left: $l"
}
# midway PID PATH: waits until PATH exists while PID runs.
midway() {
  local i
  for i in $(seq 1 1500); do
    [ -e "$2" ] && return 0
    kill -0 "$1" 2> /dev/null || return 1
    sleep 0.01
  done
  return 1
}
# Waits until no ffmpeg writes PATTERN (the orphan of a killed run finishes its file).
no_ffmpeg_on() {
  local i
  for i in $(seq 1 500); do
    pgrep -f -- "$1" > /dev/null || return 0
    sleep 0.02
  done
  fail "an ffmpeg writing $1 is still running"
}
dead_pid() {  # a pid no process has: a reaped child's
  sh -c 'exit 0' &
  local p=$!
  wait "$p"
  echo "$p"
}

# SIGKILL part-way through --frames: the staging folder stays; the next run into the same
# --frames removes it, and so does one with --force.
for force in "" --force; do
  "$bin" run "$out/s.yaml" --out "$out/k$force" --frames "$out/frames" "${render[@]}" $force \
    > /dev/null 2>&1 &
  pid=$!
  midway "$pid" "$out/.frames.partial-$pid/frame_000005.png" || fail "frames$force: not part-way"
  kill -KILL "$pid"
  wait "$pid"
  [ -d "$out/.frames.partial-$pid" ] || fail "frames$force: SIGKILL left no staging (precondition)"
  "$bin" run "$out/s.yaml" --out "$out/after$force" --frames "$out/frames" --fps 2 --size 64x48 \
    $force > /dev/null || fail "frames$force: the run after SIGKILL"
  no_leftovers "a run after SIGKILL of --frames$force"
  [ "$(ls "$out/frames" | wc -l)" -eq 4 ] || fail "frames$force: expected 4 frames"
done

# SIGKILL part-way through --video: the same for the MP4's partial file.
for force in "" --force; do
  "$bin" run "$out/s.yaml" --out "$out/kv$force" --video "$out/v.mp4" "${render[@]}" $force \
    > /dev/null 2>&1 &
  pid=$!
  midway "$pid" "$out/.v.mp4.partial-$pid" || fail "video$force: not part-way"
  sleep 0.2
  kill -KILL "$pid"
  wait "$pid"
  no_ffmpeg_on "\.v\.mp4\.partial-$pid"
  [ -e "$out/.v.mp4.partial-$pid" ] || fail "video$force: SIGKILL left no partial MP4 (precondition)"
  "$bin" run "$out/s.yaml" --out "$out/afterv$force" --video "$out/v.mp4" --fps 2 --size 64x48 \
    $force > /dev/null || fail "video$force: the run after SIGKILL"
  no_leftovers "a run after SIGKILL of --video$force"
  [ -s "$out/v.mp4" ] || fail "video$force: no MP4"
done

# A killed run's FILE.tmp.PID in its output folder: a folder holding only those of dead
# processes is free for the next run, which removes them; a live process's is another run's
# file (refused) until --force.
mkdir -p "$out/rec"
stale="$out/rec/trajectories.csv.tmp.$(dead_pid)"
echo partial > "$stale"
"$bin" run "$out/s.yaml" --out "$out/rec" > /dev/null 2> "$out/stderr" ||
  { cat "$out/stderr"; fail "a folder holding a dead run's temporary was refused"; }
[ ! -e "$stale" ] && [ -s "$out/rec/summary.json" ] || fail "the dead run's temporary stayed"
sleep 60 &
live=$!
mkdir -p "$out/rec2"
echo partial > "$out/rec2/summary.json.tmp.$live"
"$bin" run "$out/s.yaml" --out "$out/rec2" > /dev/null 2> "$out/stderr"
got=$?
[ "$got" -eq 2 ] && grep -q "already holds files" "$out/stderr" &&
  [ -e "$out/rec2/summary.json.tmp.$live" ] || fail "a live run's temporary: exit $got"
"$bin" run "$out/s.yaml" --out "$out/rec2" --force > /dev/null || fail "--force over a temporary"
[ ! -e "$out/rec2/summary.json.tmp.$live" ] || fail "--force left a temporary"
kill "$live"
wait "$live" 2> /dev/null
no_leftovers "runs into folders with temporaries"

# SIGINT and SIGTERM part-way through --video and --frames: exit 130 / 143, the record (written
# before rendering) complete, no video, no frames, no temporary and no ffmpeg left.
for sig in INT TERM; do
  "$bin" run "$out/s.yaml" --out "$out/sig$sig" --video "$out/sig$sig.mp4" \
    --frames "$out/sig${sig}frames" "${render[@]}" > /dev/null 2> "$out/stderr" &
  pid=$!
  midway "$pid" "$out/.sig${sig}frames.partial-$pid/frame_000005.png" || fail "$sig: not part-way"
  kill -"$sig" "$pid"
  wait "$pid"
  got=$?
  want=$([ "$sig" = INT ] && echo 130 || echo 143)
  [ "$got" -eq "$want" ] || { cat "$out/stderr"; fail "SIG$sig: exit $got, expected $want"; }
  no_leftovers "SIG$sig during --video/--frames"
  [ ! -e "$out/sig$sig.mp4" ] && [ ! -e "$out/sig${sig}frames" ] || fail "SIG$sig: partial output"
  [ -s "$out/sig$sig/summary.json" ] || fail "SIG$sig: the record is not complete"
  pgrep -f -- "\.sig$sig\.mp4\.partial-$pid" > /dev/null && fail "SIG$sig: ffmpeg left running"
done
# SIGINT before anything is written ends the run at once: nothing written.
"$bin" run "$out/s.yaml" --out "$out/early" --targets 100000 > /dev/null 2>&1 &
pid=$!
sleep 0.3
kill -INT "$pid"
wait "$pid"
got=$?
[ "$got" -eq 130 ] || fail "SIGINT during the mission: exit $got, expected 130"
[ ! -e "$out/early" ] || fail "SIGINT during the mission wrote its folder"

# A full disk: a small tmpfs in a private mount namespace (unshare -rm needs user namespaces;
# skipped where they are not allowed). Each run exits 1 naming ENOSPC and leaves no folder it
# made, no temporary and no partial file; with three 4 KiB pages free, the files written before
# the failure are removed with their folder.
full_disk() {
  set -uo pipefail
  local bin=$1 yaml=$2 mnt=$3 log=$4
  mount -t tmpfs -o size=256k tmpfs "$mnt" || { echo "skip: cannot mount a tmpfs"; return 0; }
  dd if=/dev/zero of="$mnt/fill" bs=4096 2> /dev/null
  check() {  # check NAME PATH...: exit 1 with ENOSPC, and none of PATH exists
    local name=$1 got
    shift
    [ "$code" -eq 1 ] || { cat "$log"; echo "FAIL: full disk, $name: exit $code, expected 1"; exit 1; }
    grep -q "No space left on device" "$log" || { cat "$log"; echo "FAIL: $name: message"; exit 1; }
    for p in "$@"; do
      [ ! -e "$p" ] || { ls -laR "$mnt"; echo "FAIL: full disk, $name: $p left behind"; exit 1; }
    done
    got=$(find "$mnt" ! -path "$mnt" ! -name fill ! -path "$mnt/keep*")
    [ -z "$got" ] || { echo "FAIL: full disk, $name: left $got"; exit 1; }
  }
  "$bin" run "$yaml" --out "$mnt/a/b/run" > /dev/null 2> "$log"; code=$?
  check run "$mnt/a"
  "$bin" plan "$yaml" --out "$mnt/plan" > /dev/null 2> "$log"; code=$?
  check plan "$mnt/plan"
  "$bin" montecarlo "$yaml" --planners grid --initial-conditions 1 --targets 5 --no-plots \
    --out "$mnt/mc" > /dev/null 2> "$log"; code=$?
  check montecarlo "$mnt/mc"
  mkdir "$mnt/keep"
  "$bin" run "$yaml" --out "$mnt/keep/rec" --frames "$mnt/f/frames" --fps 2 --size 64x48 \
    > /dev/null 2> "$log"; code=$?
  check frames "$mnt/f"
  "$bin" run "$yaml" --out "$mnt/keep/rec2" --video "$mnt/keep/v.mp4" --fps 2 --size 64x48 \
    > /dev/null 2> "$log"; code=$?
  [ "$code" -eq 1 ] || { cat "$log"; echo "FAIL: full disk, video: exit $code"; exit 1; }
  [ -z "$(find "$mnt/keep" -name '*.mp4*')" ] || { echo "FAIL: full disk: video left"; exit 1; }
  rm -rf "$mnt/keep"
  # Three pages free: trajectories.csv (4112 bytes) and controls.csv fit, target.csv does not.
  truncate -s -12288 "$mnt/fill"
  "$bin" run "$yaml" --out "$mnt/run2" > /dev/null 2> "$log"; code=$?
  check "run, part-way" "$mnt/run2"
  echo "ok: full disk"
}
if unshare -rm true 2> /dev/null; then
  mkdir -p "$out/mnt"
  result=$(unshare -rm bash -c "$(declare -f full_disk); full_disk \"\$@\"" _ \
    "$bin" "$out/s.yaml" "$out/mnt" "$out/full.log")
  echo "$result"
  case $result in *FAIL*) exit 1 ;; esac
else
  echo "skip: full-disk checks need unshare -rm (user and mount namespaces)"
fi
no_leftovers "the whole test"
echo "ok: temporaries of killed and interrupted runs are removed; a full disk leaves nothing"
