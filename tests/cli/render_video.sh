#!/usr/bin/env bash
# `run --video` makes an H.264 MP4 of exactly N = T fps frames; `--frames` writes N PNGs of the
# asked size, top row first; nothing temporary is left beside them.
set -euo pipefail
bin=$1 scenario=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# paper_fig5: (0, 50] s at 2 fps -> 100 frames.
"$bin" run "$scenario" --out "$out/run" --video "$out/mission.mp4" --frames "$out/frames" \
  --fps 2 --size 320x180 > "$out/log"
probe=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$out/mission.mp4")
[ "$probe" = "h264,320,180,100" ] || fail "ffprobe says '$probe', expected h264,320,180,100"
[ "$(ls "$out/frames" | wc -l)" -eq 100 ] || fail "expected 100 PNG frames"
[ -s "$out/frames/frame_000001.png" ] && [ -s "$out/frames/frame_000100.png" ] || fail "frame names"
# PNG IHDR: width and height as big-endian 32-bit integers at bytes 16..23.
read -r w h < <(od -An -tu1 -j16 -N8 "$out/frames/frame_000050.png" |
  awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
[ "$w" -eq 320 ] && [ "$h" -eq 180 ] || fail "frame is ${w}x${h}, expected 320x180"
[ "$(ls -A "$out" | sort | tr '\n' ' ')" = "frames log mission.mp4 run " ] \
  || fail "unexpected files: $(ls -A "$out")"
# Refuses to overwrite a video or reuse a frames directory without --force.
set +e
"$bin" run "$scenario" --out "$out/run2" --video "$out/mission.mp4" 2> "$out/err"; code=$?
set -e
[ "$code" -eq 2 ] && grep -q "already exists" "$out/err" || fail "overwrote a video (exit $code)"
echo "ok: 100-frame h264 MP4 and 100 PNG frames"
