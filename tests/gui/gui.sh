#!/usr/bin/env bash
# beadpack-gui under Xvfb (docs/gui.md, "Automation"): each lesson's automation screenshot is non-blank and
# changes when a setting changes; clean exits; bad input → one stderr line, exit 2; no
# display → a one-line pointer to `beadpack render`, exit 2. Small N, few frames: seconds.
set -u
gui="$(realpath "$1")"; scratch="$2"; rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run not installed (tools/install-deps installs xvfb, xauth)"; exit 1; }
run() {  # run NAME args...: automation run under a fresh Xvfb; must exit 0 and write NAME.png
  local name="$1"; shift
  xvfb-run -a -s "-screen 0 1280x800x24" "$gui" --size 1280x720 "$@" --screenshot "$name.png" >"$name.out" 2>"$name.err"
  local rc=$?
  if [ $rc -ne 0 ] || [ ! -s "$name.png" ]; then echo "FAIL: $name ($*) rc=$rc"; cat "$name.err"; fail=1; return; fi
  # non-blank: more than 10 % of the pixels differ from the most common colour, > 50 colours
  "$gui" --image-info "$name.png" >"$name.info"
  awk '{split($3,c,"="); split($4,b,"="); exit !(c[2] > 50 && b[2] > 0.10)}' "$name.info" \
    || { echo "FAIL: $name screenshot looks blank: $(cat "$name.info")"; fail=1; }
}
differs() {  # differs A B: the two screenshots differ in more than 0.5 % of the pixels
  "$gui" --image-diff "$1.png" "$2.png" >"$1-$2.diff"
  awk '{split($3,f,"="); exit !(f[2] > 0.005)}' "$1-$2.diff" || { echo "FAIL: $1 vs $2 identical: $(cat "$1-$2.diff")"; fail=1; }
}
# Paused: the first published state, so the pair differs only by the setting.
run shear_plain  --lesson shear --set n=120 --paused --frames 6 --set chains=off
run shear_chains --lesson shear --set n=120 --paused --frames 6 --set chains=on
differs shear_plain shear_chains
run shear_play   --lesson shear --preset classroom --set n=100 --frames 10
run slider_sine  --lesson slider --paused --wait-ready 60 --frames 3 --set profile=sine
run slider_saw   --lesson slider --paused --wait-ready 60 --frames 3 --set profile=sawtooth --set mode=piston
differs slider_sine slider_saw
run coll_low  --lesson collision --paused --wait-ready 60 --frames 3 --set zeta=0.05
run coll_high --lesson collision --paused --wait-ready 60 --frames 3 --set zeta=0.98
differs coll_low coll_high
# analogy: the equivalent slider vs a sine of the same μ_D (paused: the first published state);
# a change of N changes f and the profile; a short live run shears and moves the slider.
run analogy_eq   --lesson analogy --set n=120 --paused --frames 6 --set profile=equivalent
run analogy_sine --lesson analogy --set n=120 --paused --frames 6 --set profile=sine
differs analogy_eq analogy_sine
run analogy_n400 --lesson analogy --set n=400 --paused --frames 6 --set profile=equivalent
differs analogy_eq analogy_n400
run analogy_play --lesson analogy --set n=100 --set skip_o=on --frames 40

check_bad() {  # args...: exit 2, exactly one line on stderr, no crash
  "$gui" "$@" >bad.out 2>bad.err; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <bad.err)" -ne 1 ]; then echo "FAIL: '$*' gave rc=$rc:"; cat bad.err; fail=1; fi
}
check_bad --lesson nope --frames 3
check_bad --lesson shear --preset no-such-preset --frames 3
check_bad --lesson shear --set n --frames 3
check_bad --lesson shear --set n=5000 --frames 3
check_bad --lesson shear --set n=abc --frames 3
check_bad --lesson shear --set bogus=1 --frames 3
check_bad --lesson slider --set profile=zigzag --frames 3
check_bad --lesson collision --set zeta=nan --frames 3
check_bad --lesson analogy --set profile=zigzag --frames 3
check_bad --lesson analogy --set mu_static=-1 --frames 3
check_bad --lesson analogy --set n=10 --frames 3
check_bad --frames 0
check_bad --screenshot x.png
# With a display and no --frames (an interactive start): bad input must still exit 2 with one
# line before any window opens, not run forever (docs/gui.md, "Start it"). Bounded by timeout: 124 = it hung.
check_bad_display() {  # args...
  timeout 30 xvfb-run -a -s "-screen 0 1280x800x24" "$gui" "$@" >badd.out 2>badd.err; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <badd.err)" -ne 1 ]; then echo "FAIL: with a display, '$*' gave rc=$rc:"; cat badd.err; fail=1; fi
}
check_bad_display --bogus
check_bad_display --lesson bogus
check_bad_display --preset nope
check_bad_display --set garbage
check_bad_display --samples 17
check_bad_display --wait-ready nan
check_bad_display --lesson slider --set profile=zigzag
# No display: one line pointing to `beadpack render`, exit 2.
env -u DISPLAY -u WAYLAND_DISPLAY "$gui" --lesson shear --frames 3 >nodisp.out 2>nodisp.err; rc=$?
if [ $rc -ne 2 ] || [ "$(wc -l <nodisp.err)" -ne 1 ] || ! grep -q "beadpack render" nodisp.err; then
  echo "FAIL: no display gave rc=$rc:"; cat nodisp.err; fail=1
fi
[ $fail -eq 0 ] && echo "gui: all checks passed"
exit $fail
