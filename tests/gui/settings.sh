#!/usr/bin/env bash
# beadpack-gui settings files, presets menu, remembered scale and the friction-law lesson
# (docs/gui.md):
#  - --save-settings writes the lesson, its settings and the scale; --settings reads them back
#    to the same picture; bad settings files exit 2 with one line (with a display);
#  - every classroom preset opens its lesson; a bad remembered file is a message in the window;
#  - the UI scale is remembered across runs ($BEADPACK_GUI_CONFIG);
#  - the friction lesson's points from a run file are `beadpack analyze`'s numbers; a live
#    ladder reaches its end; its layout holds at 1024x640.
#   settings.sh GUI SCRATCH BEADPACK
set -u
gui="$(realpath "$1")"; scratch="$2"; bp="$(realpath "$3")"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run not installed (tools/install-deps installs xvfb, xauth)"; exit 1; }
export BEADPACK_GUI_CONFIG="$PWD/config/gui.toml"
xrun() { timeout 200 xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$@"; }
ok() {  # ok NAME args...: exit 0
  local name="$1"; shift
  xrun "$@" >"$name.out" 2>"$name.err" || { echo "FAIL: $name ($*) rc=$?"; cat "$name.err"; fail=1; }
}
bad() {  # bad args...: exit 2 and exactly one stderr line
  xrun "$@" >bad.out 2>bad.err; local rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <bad.err)" -ne 1 ]; then echo "FAIL: '$*' gave rc=$rc:"; cat bad.err; fail=1; fi
}

# 1. Save → load: same lesson, settings and scale, same picture (paused: the first state).
ok save --lesson slider --set profile=sawtooth --set height=0.2 --set mode=piston --scale 1.3 --paused --wait-ready 60 \
  --frames 3 --size 1280x720 --screenshot saved.png --save-settings s.toml
grep -q "^lesson = .slider.$" s.toml && grep -q '^scale = 1.3$' s.toml && grep -q "^profile = .sawtooth.$" s.toml \
  && grep -q "^height = .0.2.$" s.toml || { echo "FAIL: s.toml lacks lesson/scale/settings:"; cat s.toml; fail=1; }
ok load --settings s.toml --paused --wait-ready 60 --frames 3 --size 1280x720 --screenshot loaded.png
grep -q "lesson slider," load.err && grep -q "scale=1.30" load.err || { echo "FAIL: --settings did not restore lesson/scale:"; cat load.err; fail=1; }
"$gui" --image-diff saved.png loaded.png >sl.diff
awk '{split($2,m,"="); split($3,f,"="); exit !(f[2] < 0.002)}' sl.diff || { echo "FAIL: loaded settings draw another picture: $(cat sl.diff)"; fail=1; }
# Every lesson's settings survive a save and a load (the saved files are identical).
for l in shear analogy friction; do ok "save_$l" --lesson "$l" --set n=120 --paused --frames 2 --save-settings "$l.toml"; done
ok save_collision --lesson collision --set zeta=0.3 --paused --frames 2 --save-settings collision.toml
for l in shear collision analogy friction; do
  [ -s "$l.toml" ] || { echo "FAIL: no $l.toml"; fail=1; continue; }
  ok "reload_$l" --settings "$l.toml" --paused --frames 2 --save-settings "$l-again.toml"
  cmp -s "$l.toml" "$l-again.toml" || { echo "FAIL: $l settings changed in a round trip:"; diff "$l.toml" "$l-again.toml"; fail=1; }
done

# 2. Bad settings files: one line, exit 2, before any window.
printf 'title = "x"\n[gui\nlesson = 3\n' >malformed.toml
printf '[gui]\nlesson = "nope"\n' >lesson.toml
printf '[gui]\nlesson = "shear"\n[gui.settings]\nn = 0\n' >value.toml
printf '[gui]\nlesson = "shear"\n[gui.settings]\nbogus = 1\n' >key.toml
printf '[gui]\nscale = 9\n' >scale.toml
printf '[gui]\nlesson = "shear"\n[gui.settings]\nn = [1, 2]\n' >array.toml
printf '\000\001\002' >binary.toml
mkfifo fifo.toml
for f in malformed.toml lesson.toml value.toml key.toml scale.toml array.toml binary.toml fifo.toml missing.toml; do bad --settings "$f" --frames 1; done
bad --settings s.txt --frames 1
bad --save-settings out.txt --frames 1
bad --save-settings /proc/x.toml --frames 1

# 3. Presets: every preset with a [gui] lesson opens that lesson (at the default scale).
rm -rf config
presets=$("$gui" --list | awk '$1 == "preset" && $2 ~ /^classroom-/ {print $2}')
[ "$(echo "$presets" | wc -w)" -ge 7 ] || { echo "FAIL: fewer than 7 classroom presets: $presets"; fail=1; }
for p in $presets; do
  want=${p#classroom-}
  [ "$want" = static ] && want=shear  # procedure S is the shear lesson's (tests/gui/static.sh)
  ok "preset_$p" --preset "$p" --paused --frames 2 --size 1024x640 --screenshot "preset_$p.png"
  grep -q "lesson $want," "preset_$p.err" || { echo "FAIL: preset $p did not open lesson $want:"; cat "preset_$p.err"; fail=1; }
done

# 4. The remembered scale: written at exit when it changed, used when --scale is not given;
#    a bad remembered file is a message in the window, not a refusal.
rm -rf config
ok rem1 --lesson collision --paused --frames 2 --scale 1.4
grep -q '^scale = 1.4$' config/gui.toml || { echo "FAIL: scale not remembered:"; cat config/gui.toml; fail=1; }
ok rem2 --lesson collision --paused --frames 2
grep -q "scale=1.40" rem2.err || { echo "FAIL: remembered scale not used:"; cat rem2.err; fail=1; }
ok rem3 --lesson collision --paused --frames 2 --scale 1
grep -q 'scale = 1' config/gui.toml && ! grep -q '^scale = 1.4$' config/gui.toml || { echo "FAIL: scale 1 not remembered"; fail=1; }
printf '[gui]\nscale = "big"\n' >config/gui.toml
ok rem4 --lesson collision --paused --frames 2
grep -q "shown in the window: remembered settings ignored: .*scale must be a number" rem4.err \
  || { echo "FAIL: a bad remembered file is not reported in the window:"; cat rem4.err; fail=1; }

# 5. The friction lesson. Points from a run file are analyze's numbers (one analysis).
"$bp" prepare --n 100 --kappa 1000 --max-steps 400000 -o pack.h5 >/dev/null 2>&1 || { echo "FAIL: prepare"; exit 1; }
"$bp" shear pack.h5 --inertia 0.05 --strain 0.6 -o d05.h5 >/dev/null 2>&1 || { echo "FAIL: shear"; exit 1; }
mu=$("$bp" analyze d05.h5 --json | python3 -c 'import json,sys; j=json.load(sys.stdin); print("%.4f %.4f" % (j["mu"], j["phi"]))')
ok friction_files --lesson friction --set runs=d05.h5 --set live=off --frames 3 --size 1024x640 --screenshot friction_files.png
set -- $mu
grep -q "I = 0.05 μ\* = $1 Φ = $2" friction_files.err || { echo "FAIL: friction point differs from analyze ($mu):"; cat friction_files.err; fail=1; }
bad --lesson friction --set runs=pack.h5 --frames 1
bad --lesson friction --set ladder=0.1,abc --frames 1
bad --lesson friction --set ladder=2 --frames 1
# A live ladder of two I on a small packing runs to its end, one point per I.
ok friction_live --lesson friction --set n=60 --set ladder=0.1,0.05 --set strain=0.3 --set speed=2000 \
  --wait-ready 120 --frames 400 --size 1024x640 --screenshot friction_live.png
grep -q "ladder done: 2 inertial numbers" friction_live.err || { echo "FAIL: live ladder not done:"; cat friction_live.err; fail=1; }
grep -q "help_visible=1 panel_overflow_x=0 " friction_live.err || { echo "FAIL: friction layout at 1024x640: $(grep layout: friction_live.err)"; fail=1; }
grep -h "layout:" ./*.err | sort | uniq -c | sed 's/^/  /'
[ $fail -eq 0 ] && echo "settings: all checks passed"
exit $fail
