#!/usr/bin/env bash
# beadpack info: help, and one-line exit-2 errors for every kind of unusable file.
# (A valid run file is covered by tests/test_run_file.cpp; here only the CLI contract.)
set -u
bp="$1"; scratch="$2"; mkdir -p "$scratch"
fail=0
check_bad() {  # expected-substring args...: must exit 2 with exactly one stderr line containing it
  want="$1"; shift
  "$bp" "$@" >"$scratch/out" 2>"$scratch/err"; rc=$?
  lines=$(wc -l <"$scratch/err")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q -- "$want" "$scratch/err"; then
    echo "FAIL: '$*' gave rc=$rc with $lines stderr lines (wanted '$want'):"; cat "$scratch/err"; fail=1
  fi
  if [ -s "$scratch/out" ]; then echo "FAIL: '$*' wrote to stdout"; fail=1; fi
}
printf 'not a run file\n' >"$scratch/text.h5"
head -c 8192 /dev/urandom >"$scratch/noise.h5"
: >"$scratch/empty.h5"
mkdir -p "$scratch/folder.h5"
check_bad "no such file" info "$scratch/absent.h5"
check_bad "no such file" info "$scratch/absent.h5" --json
check_bad "not an HDF5 file" info "$scratch/text.h5"
check_bad "not an HDF5 file" info "$scratch/text.h5" --json
check_bad "not an HDF5 file" info "$scratch/noise.h5"
check_bad "not an HDF5 file" info "$scratch/empty.h5"
check_bad "folder" info "$scratch/folder.h5"
check_bad "FILE" info
check_bad "no-such-flag" info "$scratch/text.h5" --no-such-flag
if command -v h5mkgrp >/dev/null; then
  rm -f "$scratch/foreign.h5"
  h5mkgrp "$scratch/foreign.h5" /data
  check_bad "not a beadpack run file" info "$scratch/foreign.h5"
  size=$(stat -c %s "$scratch/foreign.h5")
  head -c $((size / 2)) "$scratch/foreign.h5" >"$scratch/truncated.h5"
  check_bad "truncated" info "$scratch/truncated.h5"
fi
"$bp" info --help | grep -q -- "--json" || { echo "FAIL: info --help"; fail=1; }
# A real run file, when `beadpack prepare` is available: a short, unequilibrated
# procedure O (exit 3 is fine) still writes a complete file with a checkpoint.
rm -f "$scratch/prep.h5"
"$bp" prepare --n 16 --max-steps 2000 -o "$scratch/prep.h5" >/dev/null 2>&1
if [ -f "$scratch/prep.h5" ]; then
  "$bp" info "$scratch/prep.h5" >"$scratch/info.txt" 2>"$scratch/err" || { echo "FAIL: info on a prepared file"; cat "$scratch/err"; fail=1; }
  grep -q "N = 16" "$scratch/info.txt" || { echo "FAIL: info text"; cat "$scratch/info.txt"; fail=1; }
  "$bp" info "$scratch/prep.h5" --json >"$scratch/info.json" || { echo "FAIL: info --json rc"; fail=1; }
  python3 - "$scratch/info.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("procedure", "n", "kappa", "zeta", "inertia", "series_rows", "snapshots", "increments",
          "checkpoint", "strain_range", "results"):
    assert k in d, k
assert d["procedure"] == "O" and d["n"] == 16 and d["checkpoint"] is True, d
PY
  if command -v h5dump >/dev/null; then
    h5dump -A -a /h5md/version "$scratch/prep.h5" | grep -q "1, 1" || { echo "FAIL: /h5md version"; fail=1; }
  fi
else
  echo "note: beadpack prepare unavailable; valid-file checks skipped"
fi
[ $fail -eq 0 ] && echo "info CLI: all checks passed"
exit $fail
