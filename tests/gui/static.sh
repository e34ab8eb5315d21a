#!/usr/bin/env bash
# Procedure S in class (docs/gui.md, lesson `shear`): the shear lesson drives the StaticDriver
# of `beadpack static`; its bottom plots show Φ, z and γ against τ/P, one point per increment
# in equilibrium. Checked here:
#  - the classroom-static preset opens the shear lesson in procedure S with its budget (2e5
#    steps per increment, stated on screen) and its S plot gets a point (not to failure: the
#    whole run takes minutes, docs/teachers.md);
#  - the S state lays out at 1024x640 and 1920x1080 (non-blank, Help inside, no overflow);
#  - a run driven to failure (δτ = 0.5 P) marks the failing τ and reports μ_stat;
#  - bad budgets (--set, preset) exit 2 with one line, with a display.
#   static.sh GUI SCRATCH
set -u
gui="$(realpath "$1")"; scratch="$2"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run not installed (tools/install-deps installs xvfb, xauth)"; exit 1; }
xrun() { timeout 300 xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$@"; }
increments() { sed -n 's/.*; \([0-9]*\) increments in equilibrium.*/\1/p' "$1" | tail -1; }
layout_ok() {  # layout_ok NAME SIZE: screenshot of that size, non-blank, layout line clean
  "$gui" --image-info "$1.png" >"$1.info"
  awk -v want="$2" '{split($1,w,"="); split($2,h,"="); split($3,c,"="); split($4,b,"=");
       exit !(w[2] "x" h[2] == want && c[2] > 50 && b[2] > 0.10)}' "$1.info" \
    || { echo "FAIL: $1 screenshot blank or of the wrong size: $(cat "$1.info")"; fail=1; }
  grep -q "help_visible=1 panel_overflow_x=0 .* lesson_overflow_x=0$" "$1.err" || { echo "FAIL: $1 layout: $(grep 'layout:' "$1.err")"; fail=1; }
}

# 1. The preset: procedure O (256 beads), then S; a few increments in equilibrium.
t0=$(date +%s)
xrun --preset classroom-static --size 1024x640 --wait-ready 240 --frames 600 --screenshot preset.png >preset.out 2>preset.err \
  || { echo "FAIL: preset rc=$?"; cat preset.err; fail=1; }
echo "classroom-static: $(($(date +%s) - t0)) s for O and 600 frames of S; $(grep 'lesson shear' preset.err)"
grep -q "lesson shear,.*Procedure S: .*budget 2e+05 (paper: 5e7)" preset.err \
  || { echo "FAIL: the preset did not run procedure S with its budget:"; cat preset.err; fail=1; }
k=$(increments preset.err)
[ "${k:-0}" -ge 1 ] || { echo "FAIL: the preset's S plot has ${k:-no} points (want >= 1):"; cat preset.err; fail=1; }
layout_ok preset 1024x640

# 2. The S state at both sizes (small N: O takes a few seconds).
for size in 1024x640 1920x1080; do
  xrun --lesson shear --set n=100 --set procedure=S --set dtau=0.02 --size "$size" --wait-ready 120 --frames 200 \
    --screenshot "s_$size.png" >"s_$size.out" 2>"s_$size.err" || { echo "FAIL: S at $size rc=$?"; cat "s_$size.err"; fail=1; }
  k=$(increments "s_$size.err")
  [ "${k:-0}" -ge 1 ] || { echo "FAIL: S at $size has no point:"; cat "s_$size.err"; fail=1; }
  layout_ok "s_$size" "$size"
done

# 3. To failure: τ = 0 equilibrates (the packing of O settles under S's control, up to ~1e5
#    steps here), τ = δτ = 0.5 P is far above μ_stat (Table VII) and fails; the status says which
#    τ failed and μ_stat = the last equilibrated τ (Eq. 19), one δτ below it.
xrun --lesson shear --set n=100 --set procedure=S --set dtau=0.5 --set s_budget=200000 --set speed=2000 --size 1280x720 \
  --wait-ready 120 --frames 700 --screenshot fail.png >fail.out 2>fail.err || { echo "FAIL: to failure rc=$?"; cat fail.err; fail=1; }
line=$(grep "lesson shear" fail.err)
echo "$line" | grep -q "done: mu_stat = " || { echo "FAIL: S with a 2000-step budget did not fail:"; cat fail.err; fail=1; }
python3 - "$line" <<'EOF' || fail=1
import re, sys
line = sys.argv[1]
m = re.search(r"largest equilibrated ([0-9.]+) P.*mu_stat = ([0-9.]+) \(τ = ([0-9.]+) did not", line)
if not m:
    print("FAIL: cannot read the failure line:", line); sys.exit(1)
tmax, mustat, failed = map(float, m.groups())
if abs(mustat - tmax) > 1e-9 or abs(failed - tmax - 0.5) > 1e-9:
    print("FAIL: mu_stat %g, largest equilibrated %g, failed at %g (want failed = largest + 0.5)" % (mustat, tmax, failed))
    sys.exit(1)
EOF

# 4. Bad budgets: one line, exit 2, before any window.
bad() {
  xrun "$@" >bad.out 2>bad.err; local rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <bad.err)" -ne 1 ]; then echo "FAIL: '$*' gave rc=$rc:"; cat bad.err; fail=1; fi
}
bad --lesson shear --set s_budget=10 --frames 1
bad --lesson shear --set s_budget=2e5x --frames 1
bad --lesson shear --set procedure=Q --frames 1
printf '[control]\nmax_steps_per_increment = 10\n[gui]\nlesson = "shear"\n' >tiny.toml
bad --preset tiny.toml --frames 1
printf '[control]\nmax_steps_per_increment = 100000000\n[gui]\nlesson = "shear"\n' >huge.toml
bad --preset huge.toml --frames 1
[ $fail -eq 0 ] && echo "static: all checks passed"
exit $fail
