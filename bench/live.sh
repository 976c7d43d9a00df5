#!/bin/sh
# bench/live.sh LESSON_DIR [LESSON ...]: the live window's cost, under a private Xvfb.
# For each lesson (default 01_translation and 12_slerp) at 1280x720 with 4x MSAA: the CPU
# share while idle (3 s), then playing for 5 s (Space): the CPU share (all the process's
# threads), the pictures drawn per second, each picture's time on the pictures' thread
# (draw, resolve, readback, captions, the window's pixels) and each window frame's (the
# upload, the controls, the copy and the swap), median and 95th percentile, as the window
# reports them (HOMOGEN_LIVE_STATS). docs/performance.md has the figures.
set -eu
dir=$1
shift
[ $# -gt 0 ] || set -- 01_translation 12_slerp
. "$(dirname "$0")/../tests/live/xvfb.sh"
hz=$(getconf CLK_TCK)
err=$(mktemp)
for lesson in "$@"; do
  HOMOGEN_LIVE_STATS=1 "$dir/$lesson" --live --size 1280x720 --samples 4 >/dev/null 2>"$err" &
  app=$!
  wid=$(find_window "$lesson")
  sleep 1
  t0=$(ticks)
  sleep 3
  t1=$(ticks)
  xdotool key --window "$wid" space
  sleep 5
  t2=$(ticks)
  last_key q
  wait $app || true
  app=""
  stats=$(grep '^live:' "$err")
  pictures=$(echo "$stats" | sed -n 's/.*playing, \([0-9]*\) pictures.*/\1/p')
  echo "$lesson: idle $(awk -v t=$((t1 - t0)) -v hz=$hz 'BEGIN {printf "%.1f", 100 * t / hz / 3}')% of a core;" \
    "playing $(awk -v t=$((t2 - t1)) -v hz=$hz 'BEGIN {printf "%.0f", 100 * t / hz / 5}')% of a core," \
    "$(awk -v p="$pictures" 'BEGIN {printf "%.1f", p / 5}') pictures/s; ${stats#live: }"
done
rm -f "$err"
