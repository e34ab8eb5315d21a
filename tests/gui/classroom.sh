#!/usr/bin/env bash
# beadpack-gui in class (docs/gui.md): recordings keep real time; a run file replays to its last
# snapshot (D, imported, Q); every lesson lays out at 1024x640 and 1920x1080 (non-blank, Help
# button inside the window, no panel content wider than the panel) and at --scale 1.5 (1.3 at
# 1024x640 for the slider); a Q run drives the analogy and gives the friction lesson its I = 0
# point (docs/validation.md, "Procedure Q"). Procedure S's state: tests/gui/static.sh. Small N, few frames.
#   classroom.sh GUI SCRATCH BEADPACK
set -u
gui="$(realpath "$1")"; scratch="$2"; bp="$(realpath "$3")"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run not installed (tools/install-deps installs xvfb, xauth)"; exit 1; }
xrun() { timeout 120 xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" "$@"; }
shot() {  # shot NAME WxH args...: screenshot at that size, non-blank, layout line checked
  local name="$1" size="$2"; shift 2
  xrun --size "$size" "$@" --screenshot "$name.png" >"$name.out" 2>"$name.err"
  local rc=$?
  if [ $rc -ne 0 ] || [ ! -s "$name.png" ]; then echo "FAIL: $name ($*) rc=$rc"; cat "$name.err"; fail=1; return; fi
  "$gui" --image-info "$name.png" >"$name.info"
  awk -v want="$size" '{split($1,w,"="); split($2,h,"="); split($3,c,"="); split($4,b,"=");
       exit !(w[2] "x" h[2] == want && c[2] > 50 && b[2] > 0.10)}' "$name.info" \
    || { echo "FAIL: $name screenshot blank or of the wrong size: $(cat "$name.info")"; fail=1; }
  grep -q "help_visible=1 panel_overflow_x=0 .* lesson_overflow_x=0$" "$name.err" \
    || { echo "FAIL: $name layout: $(grep 'layout:' "$name.err")"; fail=1; }
}

# A small run file with snapshots (the replay and its cursor).
"$bp" prepare --n 100 --kappa 1000 --max-steps 400000 -o pack.h5 >/dev/null 2>&1 || { echo "FAIL: prepare"; exit 1; }
"$bp" shear pack.h5 --inertia 0.05 --strain 0.2 --snapshot-every-strain 0.05 -o run.h5 >/dev/null 2>&1 \
  || { echo "FAIL: shear"; exit 1; }
snaps=$("$bp" info run.h5 | awk '/^ *snapshots/ {print $2 + 0; exit}')
[ "${snaps:-0}" -ge 3 ] || { echo "FAIL: run.h5 has ${snaps:-no} snapshots"; exit 1; }

# Replay: `beadpack-gui RUN.h5` plays to the last snapshot and stops there (loop off); paused,
# it shows the first; the two pictures differ.
xrun --size 1280x720 run.h5 --set replay_speed=4 --set loop=off --frames 120 --screenshot replay_end.png >replay_end.out 2>replay_end.err \
  || { echo "FAIL: replay rc=$?"; cat replay_end.err; fail=1; }
grep -q "snapshot $snaps/$snaps, .*end of run" replay_end.err \
  || { echo "FAIL: replay did not reach snapshot $snaps/$snaps:"; cat replay_end.err; fail=1; }
xrun --size 1280x720 --lesson replay --set file=run.h5 --paused --frames 3 --screenshot replay_start.png >replay_start.out 2>replay_start.err \
  || { echo "FAIL: paused replay"; cat replay_start.err; fail=1; }
grep -q "snapshot 1/$snaps," replay_start.err || { echo "FAIL: paused replay not at snapshot 1:"; cat replay_start.err; fail=1; }
"$gui" --image-diff replay_start.png replay_end.png >replay.diff
awk '{split($3,f,"="); exit !(f[2] > 0.005)}' replay.diff || { echo "FAIL: replay start and end identical: $(cat replay.diff)"; fail=1; }
# The packing from procedure O (no time series) replays too.
xrun --size 1280x720 pack.h5 --frames 3 >pack.out 2>pack.err || { echo "FAIL: replay of a packing"; cat pack.err; fail=1; }
# A run imported from LAMMPS dumps (here: our own run exported as a dump and read back) replays
# to its end (a nearly constant Φ series once hung the plot's tick search).
"$bp" export run.h5 --format lammps-dump -o dump >/dev/null 2>&1 && "$bp" import-lammps dump/* --kappa 1000 -o imported.h5 >/dev/null 2>&1 \
  || { echo "FAIL: export/import-lammps for the replay"; fail=1; }
xrun --size 1280x720 imported.h5 --set replay_speed=4 --set loop=off --frames 120 >imp.out 2>imp.err \
  || { echo "FAIL: replay of an imported run rc=$?"; cat imp.err; fail=1; }
grep -q "snapshot $snaps/$snaps, .*end of run" imp.err || { echo "FAIL: imported replay did not reach its end:"; cat imp.err; fail=1; }
# A procedure-Q run (athermal quasistatic shear, I = 0; docs/validation.md): it replays to its end, the
# analogy lesson replays it with one slider fall per stress drop to its last strain, and the
# friction lesson shows its I = 0 point with analyze's numbers (one analysis).
"$bp" quasistatic pack.h5 --strain 0.05 --dgamma 1e-3 --snapshot-every-strain 0.01 -o q.h5 >q.log 2>&1 \
  || { echo "FAIL: quasistatic"; cat q.log; exit 1; }
qsnaps=$("$bp" info q.h5 | awk '/^ *snapshots/ {print $2 + 0; exit}')
xrun --size 1280x720 q.h5 --set replay_speed=4 --set loop=off --frames 120 >qreplay.out 2>qreplay.err \
  || { echo "FAIL: replay of a Q run rc=$?"; cat qreplay.err; fail=1; }
grep -q "snapshot $qsnaps/$qsnaps, .*end of run" qreplay.err || { echo "FAIL: Q replay did not reach $qsnaps/$qsnaps:"; cat qreplay.err; fail=1; }
qend=$("$bp" info q.h5 --json 2>/dev/null | python3 -c 'import json,sys; print("%.4f" % json.load(sys.stdin)["series_strain_range"][1])' 2>/dev/null)
for size in 1024x640 1920x1080; do
  shot "analogy_q_$size" $size --lesson analogy --set file=q.h5 --set replay_speed=4 --frames 150
  grep -q "analogy replay q.h5 (procedure Q): γ = ${qend:-x} of ${qend:-x}, snapshot $qsnaps/$qsnaps, .*end of run" "analogy_q_$size.err" \
    || { echo "FAIL: analogy replay of the Q run did not reach its end (γ = ${qend:-?}):"; cat "analogy_q_$size.err"; fail=1; }
done
qa=$("$bp" analyze q.h5 --json | python3 -c 'import json,sys; j=json.load(sys.stdin); print("%.4f %.4f" % (j["mu"], j["phi"]))')
set -- $qa
for size in 1024x640 1920x1080; do
  shot "friction_q_$size" $size --lesson friction --set runs=q.h5 --set live=off --frames 3
  grep -q "Q, I = 0 μ\* = $1 Φ = $2" "friction_q_$size.err" \
    || { echo "FAIL: the friction lesson's Q point differs from analyze ($qa):"; cat "friction_q_$size.err"; fail=1; }
done

# Bad replay input: exit 2, one line, before any window.
for args in "missing.h5" "run.h5 --lesson shear" "--lesson replay --set replay_speed=8" "run.h5 --set snapshot=999" "run.h5 run.h5" \
            "--lesson analogy --set file=missing.h5" "--lesson analogy --set file=pack.h5" "--lesson analogy --set file=q.h5 --set replay_speed=9"; do
  # shellcheck disable=SC2086
  xrun $args >bad.out 2>bad.err; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <bad.err)" -ne 1 ]; then echo "FAIL: '$args' gave rc=$rc:"; cat bad.err; fail=1; fi
done

# Recording keeps real time: the movie lasts as long as the session (frames duplicated to 20 fps).
if command -v ffprobe >/dev/null; then
  xrun --size 1024x640 --lesson collision --frames 40 --record rec.mp4 >rec.out 2>rec.err || { echo "FAIL: record"; cat rec.err; fail=1; }
  wall=$(sed -n 's/.* frames in \([0-9.]*\) s .*/\1/p' rec.err)
  dur=$(ffprobe -v error -show_entries format=duration -of csv=p=0 rec.mp4)
  # Encoder start-up is inside the movie but not in the counted frames: allow 0.6 s, and 25 %.
  awk -v d="$dur" -v w="$wall" 'BEGIN { exit !(w > 0 && d > 0.75 * w - 0.1 && d < 1.25 * w + 0.6) }' \
    || { echo "FAIL: recording of $wall s lasts $dur s"; fail=1; }
  echo "recording: session $wall s, movie $dur s"
fi

# Every lesson at 1024x640 and 1920x1080 (paused: the first published state).
for size in 1024x640 1920x1080; do
  shot "shear_$size" $size --lesson shear --set n=100 --paused --frames 3
  shot "slider_$size" $size --lesson slider --paused --wait-ready 60 --frames 3
  shot "collision_$size" $size --lesson collision --paused --wait-ready 60 --frames 3
  shot "analogy_$size" $size --lesson analogy --set n=100 --paused --frames 3
  shot "replay_$size" $size run.h5 --paused --frames 3
  shot "friction_$size" $size --lesson friction --set n=100 --paused --frames 3
done
# The slider's panel at 1024x640 with --scale 1.3 (its text was cut at the right edge).
shot slider_1024_scaled 1024x640 --lesson slider --paused --wait-ready 60 --frames 3 --scale 1.3
shot slider_1024_piston 1024x640 --lesson slider --set mode=piston --paused --wait-ready 60 --frames 3 --scale 1.3
# Projector: --scale 1.5 at 1920x1080 enlarges the panel (the picture changes) and still lays out.
shot slider_scaled 1920x1080 --lesson slider --paused --wait-ready 60 --frames 3 --scale 1.5
"$gui" --image-diff slider_1920x1080.png slider_scaled.png >scale.diff
awk '{split($3,f,"="); exit !(f[2] > 0.01)}' scale.diff || { echo "FAIL: --scale 1.5 changed nothing: $(cat scale.diff)"; fail=1; }
grep -h "layout:" ./*.err | sort | uniq -c | sed 's/^/  /'
[ $fail -eq 0 ] && echo "classroom: all checks passed"
exit $fail
