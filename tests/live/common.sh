# Sourced by the live tests once $work is set: fail(), a clean $work/out to run in, and
# what a save is checked with (the window $wid, its stdout in stdout.txt).
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
rm -rf "$work"
mkdir -p "$work/out"
cd "$work"

# save N: presses s and waits for the Nth "saved" line; sets $saved and $command.
save() {
  xdotool key --window "$wid" s
  i=0
  while [ "$(grep -c '^saved ' stdout.txt)" -lt "$1" ] && [ $i -lt 100 ]; do
    sleep 0.1
    i=$((i + 1))
  done
  saved=$(sed -n 's/^saved //p' stdout.txt | sed -n "${1}p")
  command=$(sed -n 's/^  the same picture: //p' stdout.txt | sed -n "${1}p")
  [ -n "$saved" ] && [ -f "$saved" ] || fail "s saved nothing: $(cat stdout.txt stderr.txt)"
}
# same_as_still N: the headless still of the Nth printed command has the saved bytes.
same_as_still() {
  eval "$command --out still-$1.png" || fail "the printed command failed: $command"
  cmp -s "$saved" "still-$1.png" || fail "$saved is not the still of: $command"
}
