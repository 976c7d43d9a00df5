# Sourced by tests/live/live.sh and bench/live.sh: a private X server for a live window.
# Sets DISPLAY, $xvfb (its pid), $app (the lesson's, set by the caller) and a trap that
# ends both; ticks() is the CPU time $app has used, in clock ticks.
n=70
while [ -e /tmp/.X11-unix/X$n ] || [ -e /tmp/.X$n-lock ]; do n=$((n + 1)); done
Xvfb :$n -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
app=""
trap 'kill $app $xvfb 2>/dev/null || true' EXIT
export DISPLAY=:$n
i=0
while [ ! -e /tmp/.X11-unix/X$n ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -e /tmp/.X11-unix/X$n ] || {
  echo "Xvfb :$n did not start (apt-get install xvfb)" >&2
  exit 1
}
ticks() { awk '{print $14 + $15}' /proc/$app/stat; }
