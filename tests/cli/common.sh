# Sourced by the tests/cli scripts, not a test itself (tests/CMakeLists.txt leaves it out):
#   . "$(dirname "$0")/common.sh" "$@"
# Sets bp (the beadpack executable, $1), scratch ($2: emptied, then created) and fail=0, and
# defines the checks below. Output of a checked command goes to $scratch/out and $scratch/err.

bp="$1"; scratch="$2"; rm -rf "$scratch"; mkdir -p "$scratch"
fail=0

# check_bad ARGS...: `beadpack ARGS` must exit 2 with exactly one line on stderr.
check_bad() {
  "$bp" "$@" >"$scratch/out" 2>"$scratch/err"; rc=$?
  lines=$(wc -l <"$scratch/err")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ]; then
    echo "FAIL: '$*' gave rc=$rc with $lines stderr lines:"; cat "$scratch/err"; fail=1
  fi
}

# check_bad_msg WANT ARGS...: the same, and that line contains WANT.
check_bad_msg() {
  want="$1"; shift
  "$bp" "$@" >"$scratch/out" 2>"$scratch/err"; rc=$?
  lines=$(wc -l <"$scratch/err")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q -- "$want" "$scratch/err"; then
    echo "FAIL: '$*' gave rc=$rc with $lines stderr lines (wanted '$want'):"; cat "$scratch/err"; fail=1
  fi
}

# small_run N STRAIN SNAPSHOT_EVERY: a procedure-O packing pack.h5 (N beads, κ = 1000) and a
# procedure-D run run.h5 from it (I = 0.05, to STRAIN, a snapshot every SNAPSHOT_EVERY) in the
# current folder; exits the test (1) when either fails.
small_run() {
  "$bp" prepare --n "$1" --kappa 1000 --max-steps 400000 -o pack.h5 >/dev/null 2>&1 || { echo "FAIL: prepare"; exit 1; }
  "$bp" shear pack.h5 --inertia 0.05 --strain "$2" --snapshot-every-strain "$3" -o run.h5 >/dev/null 2>&1 \
    || { echo "FAIL: shear"; exit 1; }
}
