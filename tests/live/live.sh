#!/bin/sh
# The live window as a lecturer meets it, under a private Xvfb with real key presses
# (xdotool): its title; nothing drawn while idle; `s` saves a PNG that is byte for byte
# the headless still of the command it prints; `l` and a step of the progress change the
# picture; Escape and the close button (WM_DELETE_WINDOW) exit 0 and leave no temporary;
# PageDown and PageUp wrap between the last lesson and the first; every lesson opens live;
# no display is exit 5, --live with --frames or --json exit 2, nothing written. With the
# controls hidden (h) the window shows the still's pixels, read back from the X server.
#   live.sh LESSON_DIR CLOSE_WINDOW WORK SAME_AS_WINDOW CONVERT_IMAGE
set -eu
lessons=$1 close_window=$2 work=$3 same_as_window=$4 convert_image=$5
here=$(cd "$(dirname "$0")" && pwd)
lesson=$lessons/01_translation
. "$here/common.sh"

# Without a display: exit 5 and one line naming DISPLAY; nothing written.
rc=0
env -u DISPLAY -u WAYLAND_DISPLAY "$lesson" --live >stdout.txt 2>stderr.txt || rc=$?
[ $rc -eq 5 ] || fail "--live without a display: exit $rc, expected 5"
[ "$(wc -l <stderr.txt)" -eq 1 ] && grep -q "needs a display: DISPLAY" stderr.txt ||
  fail "--live without a display should say so in one line: $(cat stderr.txt)"
for extra in "--frames 3" "--json x.json"; do
  rc=0
  "$lesson" --live $extra >stdout.txt 2>stderr.txt || rc=$?
  [ $rc -eq 2 ] || fail "--live $extra: exit $rc, expected 2"
done
[ -z "$(ls -A out)" ] && [ ! -e x.json ] || fail "a refused --live wrote: $(ls -A . out)"

# A private X server (DISPLAY, ticks).
. "$here/xvfb.sh"

# start LESSON ARGS...: the lesson live, its window id in $wid, its pid in $app.
start() {
  program=$1
  shift
  "$program" --live "$@" >stdout.txt 2>stderr.txt &
  app=$!
  wid=$(find_window "$(basename "$program")") || true
  [ -n "$wid" ] && return
  state="runs"
  kill -0 $app 2>/dev/null || { rc=0; wait $app || rc=$?; state="ended with $rc"; }
  fail "$(basename "$program"): no window appeared (the lesson $state; windows:" \
    "$(xdotool search --name . getwindowname %@ 2>&1 | tr '\n' '|')): $(cat stderr.txt)"
}
# finish: the lesson's exit code in $rc once it ends (at most 10 s, else it is killed).
finish() {
  i=0
  while kill -0 $app 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
  kill $app 2>/dev/null || true
  rc=0
  wait $app || rc=$?
  app=""
  # Until the server has seen the window go: the next run's search must not find it.
  i=0
  while xdotool getwindowname "$wid" >/dev/null 2>&1 && [ $i -lt 50 ]; do
    sleep 0.1
    i=$((i + 1))
  done
}

start "$lesson" --t 1,0.5,0
[ "$(xdotool getwindowname "$wid")" = "01_translation — Translation" ] ||
  fail "the title is \"$(xdotool getwindowname "$wid")\""
# Settled: the first picture drawn (however loaded the machine), no CPU for half a second.
settle
sleep 2
idle=$(($(ticks) - before))
[ $idle -le 10 ] || fail "idle for 2 s, the window used $idle clock ticks of CPU (at most 10)"

save 1
same_as_still 1
case "$command" in *"--t 1,0.5,0"*) ;; *) fail "the command lacks --t 1,0.5,0: $command" ;; esac
first=$saved
# The window itself, the controls hidden: the still's pixels, the right way up.
"$convert_image" still-1.png still-1.ppm
xdotool key --window "$wid" h
sleep 1
shown=$("$same_as_window" "$wid" still-1.ppm) || fail "the window does not show the still: $shown"
xdotool key --window "$wid" h
xdotool key --window "$wid" l
save 2
same_as_still 2
case "$command" in *"--lang hu"*) ;; *) fail "after l the command lacks --lang hu: $command" ;; esac
cmp -s "$first" "$saved" && fail "l changed nothing in the picture"
xdotool key --window "$wid" Left
save 3
same_as_still 3
case "$command" in *"--progress 0.98"*) ;; *) fail "after Left no --progress: $command" ;; esac
cmp -s "$first" "$saved" && fail "a step of the progress changed nothing in the picture"
[ "$saved" = out/01_translation-live-3.png ] || fail "the third save is $saved"
# Predicting (p), the picture hides the panel and has no headless command: s saves nothing.
xdotool key --window "$wid" p
xdotool key --window "$wid" s
sleep 1
[ "$(grep -c '^saved ' stdout.txt)" -eq 3 ] || fail "s while predicting saved a picture"
xdotool key --window "$wid" p

last_key Escape
finish
[ "$rc" -eq 0 ] || fail "Escape: exit $rc, expected 0: $(cat stderr.txt)"

# The close button: the window manager's WM_DELETE_WINDOW.
start "$lesson"
"$close_window" "$wid" ||
  fail "close_window $wid: the lesson $(kill -0 $app 2>/dev/null && echo runs || echo ended): $(cat stderr.txt)"
finish
[ "$rc" -eq 0 ] || fail "WM_DELETE_WINDOW: exit $rc, expected 0: $(cat stderr.txt)"
leftover=$(ls -A out | grep -v '^01_translation-live-[123]\.png$' || true)
[ -z "$leftover" ] || fail "left behind in out/: $leftover"
# PageDown on the last lesson opens the first in its place (the same process, exec'd);
# PageUp goes back.
start "$lessons/14_skinning"
last_key Next
wid=$(find_window 00_pipeline) ||
  fail "PageDown on 14_skinning opened no 00_pipeline: $(cat stderr.txt)"
kill -0 $app 2>/dev/null || fail "PageDown: the lesson ended instead of opening the next"
last_key Prior
wid=$(find_window 14_skinning) ||
  fail "PageUp on 00_pipeline opened no 14_skinning: $(cat stderr.txt)"
last_key q
finish
[ "$rc" -eq 0 ] || fail "after PageDown and PageUp, q: exit $rc: $(cat stderr.txt)"

# Every lesson opens live and quits on q.
count=0
for program in "$lessons"/[0-9][0-9]_*; do
  case "$program" in *.*) continue ;; esac
  [ -f "$program" ] && [ -x "$program" ] || continue
  start "$program"
  last_key q
  finish
  [ "$rc" -eq 0 ] || fail "$(basename "$program") --live, q: exit $rc: $(cat stderr.txt)"
  count=$((count + 1))
done
[ $count -eq 15 ] || fail "$count lessons opened live, not 15"

echo "live: 15 lessons open; PageDown and PageUp wrap; title, idle ($idle ticks in 2 s), three saves equal to their stills, Escape and close"
