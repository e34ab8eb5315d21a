#!/usr/bin/env bash
# beadpack slider: bad input → exit 2 with one line on stderr; --json → the documented keys.
# Usage: bash slider.sh <path-to-beadpack> <scratch-dir>
set -u
BP="$1"
DIR="$2"
mkdir -p "$DIR"
fail=0

expect_bad() {  # expect_bad <description> <args...>
  local what="$1"; shift
  "$BP" slider "$@" >"$DIR/out" 2>"$DIR/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$DIR/err")
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || [ -s "$DIR/out" ]; then
    echo "FAIL ($what): rc=$rc, stderr lines=$lines: $(head -c 300 "$DIR/err")"
    fail=1
  fi
}

printf 'x,h\n0,0\n0.25,0.05\n0.5,0\n0.75,-0.05\n1,0\n' >"$DIR/good.csv"
printf '0,0\n0.25,0.05\n0.5,0\n0.75,-0.05\n1,0.02\n' >"$DIR/open.csv"
printf '0,0\n0.25,abc\n0.5,0\n1,0\n' >"$DIR/text.csv"
printf '0,0\n0.5,0.1\n0.4,0\n1,0\n' >"$DIR/unsorted.csv"

expect_bad "H = 0" --profile sine --height 0
expect_bad "H < 0" --profile sine --height -0.1
expect_bad "H nan" --profile sine --height nan
expect_bad "H inf" --profile sawtooth --height inf
expect_bad "H overflow" --profile sine --height 1e400
expect_bad "lambda = 0" --profile sine --wavelength 0
expect_bad "lambda < 0" --profile sawtooth --wavelength -1
expect_bad "V < 0" --profile sine --velocity -1
expect_bad "V nan" --profile sine --velocity nan
expect_bad "damping nan" --profile sine --damping nan
expect_bad "friction < 0" --profile sine --friction -0.1
expect_bad "friction wedges" --profile sawtooth --height 0.5 --friction 3
expect_bad "unknown profile" --profile bumpy
expect_bad "missing profile" --mode force
expect_bad "bad mode" --profile sine --mode sideways
expect_bad "fourier empty" --profile fourier:
expect_bad "fourier odd" --profile fourier:0.1
expect_bad "fourier text" --profile fourier:0.1,x
expect_bad "fourier nan" --profile fourier:0.1,nan
expect_bad "fourier trailing comma" --profile fourier:0.1,0.2,
expect_bad "fourier flat" --profile fourier:0,0
expect_bad "fourier with height" --profile fourier:0,0.05 --height 0.1
expect_bad "table with height" --profile "table:$DIR/good.csv" --height 0.1
expect_bad "table with wavelength" --profile "table:$DIR/good.csv" --wavelength 2
expect_bad "table missing" --profile "table:$DIR/nope.csv"
expect_bad "table not one period" --profile "table:$DIR/open.csv"
expect_bad "table not numeric" --profile "table:$DIR/text.csv"
expect_bad "table unsorted" --profile "table:$DIR/unsorted.csv"
expect_bad "sweep bad" --profile sine --sweep-velocity 0.001,abc
expect_bad "sweep negative" --profile sine --sweep-velocity=-0.001
expect_bad "periods 0" --profile sine --periods 0

check_json() {  # check_json <python-assertions> <args...>
  local code="$1"; shift
  if ! "$BP" slider "$@" --json >"$DIR/out.json" 2>"$DIR/err"; then
    echo "FAIL: beadpack slider $* --json exited non-zero: $(head -c 300 "$DIR/err")"; fail=1; return
  fi
  if ! python3 -c "
import json, math, sys
j = json.load(open(sys.argv[1]))
for k in ['mu_static', 'mu_dynamic', 'mu_static_expected', 'mu_dynamic_expected',
          'mean_vertical_velocity', 'fluct_energy', 'inertia', 'takeoffs']:
    assert k in j, 'missing key ' + k
$code
" "$DIR/out.json"; then
    echo "FAIL: JSON check for $*"; cat "$DIR/out.json"; fail=1
  fi
}

check_json "
assert abs(j['mu_static'] - math.pi * 0.1) < 1e-4, j['mu_static']
assert abs(j['mu_static_expected'] - math.pi * 0.1) < 1e-12
assert abs(j['mu_dynamic'] / 0.1 - 1) < 0.01, j['mu_dynamic']
assert abs(j['mean_vertical_velocity']) < 1e-9
assert j['takeoffs'] == 0 and j['fluct_energy'] > 0 and j['inertia'] > 0
" --profile sine --periods 4
check_json "
assert abs(j['mu_dynamic'] / j['mu_static'] - 1) < 0.01
assert j['takeoffs'] == 4
" --profile sawtooth --periods 4
check_json "
assert j['mu_dynamic'] is None and j['mu_static'] > 0
" --profile fourier:0,0.05,0,0.01 --mode force
check_json "
assert abs(j['mu_dynamic'] - 0.1) < 1e-3 and abs(j['mu_static'] - j['mu_static_expected']) < 1e-4
" --profile "table:$DIR/good.csv" --periods 3
check_json "
assert j['takeoffs'] >= 3, j['takeoffs']
" --profile sine --height 0.3 --velocity 0.55 --periods 3 --mode piston
check_json "
s = j['sweep']
assert len(s) == 2 and s[0]['inertia'] < s[1]['inertia']
assert s[0]['fluct_energy'] > s[1]['fluct_energy']
" --profile sine --mode piston --periods 3 --sweep-velocity 3e-4,3e-3

# Human-readable output names the quantities; --json prints nothing else on stdout.
"$BP" slider --profile sine --periods 2 >"$DIR/human" 2>"$DIR/err" || { echo "FAIL: human run"; fail=1; }
for w in "μ_S" "μ_D" "I_toy" "take-offs" "mean vertical velocity"; do
  grep -q "$w" "$DIR/human" || { echo "FAIL: human output lacks '$w'"; fail=1; }
done

if [ "$fail" -ne 0 ]; then echo "slider.sh: FAILED"; exit 1; fi
echo "slider.sh: all checks passed"
