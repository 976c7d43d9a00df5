#!/bin/sh
# A live window's controls driven with the mouse through a private Xvfb (xdotool moves
# the pointer and presses its button, as a hand does): a click on the --plain box, a drag
# across the first field of --t and a click on the progress slider each change the
# picture, and `s` then saves the bytes of the headless still of the command it prints.
# The window says where each control lies (HOMOGEN_LIVE_LAYOUT), so no pixel position is
# written here.
#   mouse.sh LESSON_DIR WORK
set -eu
lessons=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
lesson=$lessons/01_translation
. "$here/common.sh"
"$lesson" --out default.png || fail "the still failed"

. "$here/xvfb.sh"
HOMOGEN_LIVE_LAYOUT=1 "$lesson" --live >stdout.txt 2>stderr.txt &
app=$!
wid=$(find_window 01_translation) || true
[ -n "$wid" ] || fail "no window appeared: $(cat stderr.txt)"

# place NAME: where the window last put control NAME, once it has settled (used no CPU
# for half a second: its first frames size the controls' window): $x $y (top left), $w $h.
place() {
  settle
  line=$(grep "^live: control $1 at " stderr.txt | tail -n 1)
  [ -n "$line" ] || fail "the window gave no place for $1: $(cat stderr.txt)"
  set -- $(echo "${line#*at }" | tr ',x' '  ')
  x=$1 y=$2 w=$3 h=$4
}
# point X Y: the pointer to X, Y in the window, and a frame for ImGui to see it there.
# ImGui reads the pointer only in the window that has the keyboard focus, which a window
# manager would give it; Xvfb runs none.
point() {
  xdotool windowfocus --sync "$wid"
  xdotool mousemove --window "$wid" "$1" "$2"
  sleep 0.3
}
# save_changed N: saves, and the file is the still of the printed command and not the
# default still.
save_changed() {
  sleep 0.5  # ImGui settles in a frame or two after an input (ocornut/imgui#1206)
  save "$1"
  same_as_still "$1"
  cmp -s "$saved" default.png && fail "the mouse changed nothing in the picture: $command"
  return 0
}

# A click on the --plain box.
place --plain
point $((x + w / 2)) $((y + h / 2))
xdotool click 1
save_changed 1
case "$command" in *" --plain"*) ;; *) fail "a click on the box gave no --plain: $command" ;; esac
xdotool click 1 # off again
# A drag of 60 pixels to the right across the first field of --t (0.01 a pixel).
place --t
point $((x + w / 6)) $((y + h / 2))
xdotool mousedown 1
sleep 0.3
xdotool mousemove_relative 30 0
sleep 0.3
xdotool mousemove_relative 30 0
sleep 0.3
xdotool mouseup 1
save_changed 2
case "$command" in
  *" --plain"*) fail "a second click left --plain on: $command" ;;
  *" --t 2."*",1,-1.5"*) ;;
  *) fail "a drag across the first field of --t (default 2,1,-1.5) gave: $command" ;;
esac
# A click a quarter of the way along the progress slider.
place --progress
point $((x + w / 4)) $((y + h / 2))
xdotool click 1
save_changed 3
case "$command" in
  *" --progress 0.2"[0-9][0-9]" "*) ;; # the slider's three decimals
  *) fail "a click a quarter along the progress slider gave: $command" ;;
esac

last_key q
i=0
while kill -0 $app 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
rc=0
wait $app || rc=$?
app=""
[ $rc -eq 0 ] || fail "q: exit $rc: $(cat stderr.txt)"
echo "live.mouse: a click on --plain, a drag on --t and a click on the progress slider each saved the still of: $command"
