#!/bin/sh
# --live-script: a script's mistakes are exit 2 with one line naming FILE:LINE before
# anything opens, and without --live it is refused; under a private Xvfb a script that
# sets --t, saves, switches the language, sets the progress, plays ten frames and saves
# again gives saves that are byte for byte the stills of their printed commands, and a
# second run gives the same commands and the same bytes; a lesson option's refused value
# is named on stderr with FILE:LINE and the window goes on.
#   script.sh LESSON_DIR WORK
set -eu
lessons=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
lesson=$lessons/01_translation
. "$here/common.sh"

# refused EXPECTED ARGS...: exit 2, one line on stderr holding EXPECTED, nothing written.
refused() {
  expected=$1
  shift
  rc=0
  "$lesson" "$@" >stdout.txt 2>stderr.txt || rc=$?
  [ $rc -eq 2 ] || fail "$*: exit $rc, expected 2: $(cat stderr.txt)"
  [ "$(wc -l <stderr.txt)" -eq 1 ] && grep -qF -- "$expected" stderr.txt ||
    fail "$*: expected one line with \"$expected\": $(cat stderr.txt)"
  [ -z "$(ls -A out)" ] || fail "$*: wrote $(ls -A out)"
}
refused "--live-script is for the window of --live" --live-script none.txt
refused "--live-script: cannot read missing.txt" --live --live-script missing.txt
printf '0 key s\n\n# a comment\n2 key z\n' >bad_key.txt
refused "--live-script bad_key.txt:4: \"z\" is not a key" --live --live-script bad_key.txt
printf '3 key s\n2 key l\n' >backwards.txt
refused "backwards.txt:2: frame 2 comes before" --live --live-script backwards.txt
printf '0 set --nothing 1\n' >bad_option.txt
refused "bad_option.txt:1: \"--nothing\" is not an option" --live --live-script bad_option.txt
printf '0 set --progress 2\n' >bad_value.txt
refused "bad_value.txt:1: --progress: \"2\" is outside [0, 1]" --live --live-script bad_value.txt

cat >script.txt <<'END'
# 01_translation: a value, a save; the language and a progress, a save; ten frames
# played, a save; quit.
0 set --t 1,0.5,0
0 key s
2 key l
2 set --progress 0.25
2 key s
3 key space
13 key space
13 key s
14 key q
END
. "$here/xvfb.sh"
for run in 1 2; do
  rc=0
  "$lesson" --live --live-script script.txt >stdout-$run.txt 2>stderr-$run.txt || rc=$?
  [ $rc -eq 0 ] || fail "run $run: exit $rc: $(cat stderr-$run.txt)"
  [ "$(grep -c '^saved ' stdout-$run.txt)" -eq 3 ] ||
    fail "run $run saved $(grep -c '^saved ' stdout-$run.txt) pictures, not 3: $(cat stdout-$run.txt)"
  mkdir "run-$run"
  mv out/* "run-$run/"
done
# A lesson option's refused value is shown, as a control's is, and named on stderr.
printf '0 set --t 9,0,0\n1 key q\n' >refused.txt
rc=0
"$lesson" --live --live-script refused.txt >stdout.txt 2>stderr.txt || rc=$?
[ $rc -eq 0 ] || fail "a refused value ended the window: exit $rc: $(cat stderr.txt)"
grep -qF 'refused.txt:1: --t: "9" is outside [-4, 4]' stderr.txt ||
  fail "a refused value was not named with FILE:LINE: $(cat stderr.txt)"
cmp -s stdout-1.txt stdout-2.txt || fail "two runs printed different commands: $(cat stdout-*.txt)"
n=0
sed -n 's/^  the same picture: //p' stdout-1.txt >commands.txt
while read -r command; do
  n=$((n + 1))
  eval "$command --out still-$n.png" || fail "the printed command failed: $command"
  for run in 1 2; do
    cmp -s "run-$run/01_translation-live-$n.png" "still-$n.png" ||
      fail "run $run, save $n is not the still of: $command"
  done
done <commands.txt
expect() {
  sed -n "${1}p" commands.txt | grep -qF -- "$2" || fail "save $1 lacks $2: $(sed -n "${1}p" commands.txt)"
}
expect 1 "--t 1,0.5,0"
expect 2 "--lang hu --progress 0.25 --t 1,0.5,0"
# Playing under a script steps one frame of the 60-frame animation a window frame:
# from 0.25 (frame 14.75 of 59, rounded to 15) ten frames on is 25/59.
expect 3 "--progress 0.423728813559322"
echo "live.script: errors exit 2 naming FILE:LINE; two runs, the same three saves, each its command's still"
