# Sourced by the live tests and bench/live.sh: a private X server for a live window.
# Sets DISPLAY, $xvfb (its pid), $app (the lesson's, set by the caller) and a trap that
# ends both; ticks() is the CPU time $app has used, in clock ticks, and settle() waits
# until it uses none.
# The server chooses a free display itself and names it once it is ready (-displayfd):
# two tests that each looked for a free number could pick the same one. It never resets
# (-noreset): by default it resets when its last client leaves, as a lesson does when
# PageDown replaces it, and the next lesson opening the display then could be refused.
displayed=$(mktemp)
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp -noreset 3>"$displayed" >/dev/null 2>&1 &
xvfb=$!
app=""
trap 'kill $app $xvfb 2>/dev/null || true; rm -f "$displayed"' EXIT
i=0
while [ ! -s "$displayed" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
n=$(head -n 1 "$displayed")
[ -n "$n" ] || {
  echo "Xvfb did not start (apt-get install xvfb)" >&2
  exit 1
}
export DISPLAY=:$n
ticks() { awk '{print $14 + $15}' /proc/$app/stat; }
# settle: waits until $app has used no CPU for half a second (at most 20 s), however
# loaded the machine; $before is then its ticks.
settle() {
  i=0
  before=$(ticks)
  while [ $i -lt 40 ]; do
    sleep 0.5
    now=$(ticks)
    [ "$now" -eq "$before" ] && break
    before=$now
    i=$((i + 1))
  done
}
# find_window NAME: the id of the visible window whose title starts with "NAME " (waits
# up to 30 s). xdotool ends a search that meets a window as it closes (BadWindow: the
# lesson before it, replaced): such a search is tried again.
find_window() {
  i=0
  while [ $i -lt 60 ]; do
    found=$(xdotool search --onlyvisible --name "^$1 " 2>/dev/null | head -n 1) || true
    [ -n "$found" ] && echo "$found" && return 0
    sleep 0.5
    i=$((i + 1))
  done
  return 1
}
# last_key KEY: KEY to the window $wid, when KEY ends it or replaces its lesson (q,
# Escape, PageDown, PageUp). xdotool stops at its release, sent to a window gone by then
# (BadWindow), and the key stays held in the server, which never resets (-noreset): it
# would repeat into the next window, which would quit or page on. So it is released.
last_key() {
  xdotool key --window "$wid" "$1" 2>/dev/null || true
  xdotool keyup "$1" 2>/dev/null || true
}
