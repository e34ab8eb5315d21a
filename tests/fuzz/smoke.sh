#!/usr/bin/env bash
# One fuzz target's smoke run (tests/fuzz/CMakeLists.txt):
#   smoke.sh TARGET_BINARY NAME FIXTURES CORPUS_DIR WORK SECONDS
# 1. every seed of the target (bad-input fixtures of its kind + tests/fuzz/corpus/NAME) once;
# 2. SECONDS of fuzzing from those seeds (a copy: the repository's corpus is not changed).
# Fails on any crash, sanitizer report, broken invariant, missing seeds, or a scratch file the
# target left behind (its TMPDIR is a folder of its own that must end empty).
set -u
bin="$1"; name="$2"; fix="$3"; corpus="$4"; work="$5"; secs="$6"
rm -rf "$work"; mkdir -p "$work/seeds" "$work/artifacts" "$work/tmp"
export TMPDIR="$work/tmp"
export LSAN_OPTIONS="suppressions=$(dirname "$(realpath "$0")")/../lsan.supp:print_suppressions=0"
case "$name" in
  fuzz_preset)   globs=("$fix"/preset_*.toml "$corpus/../../../assets/presets"/*.toml) ;;
  fuzz_dump)     globs=("$fix"/dump*.lammpstrj) ;;
  fuzz_runfile)  globs=("$fix"/*.h5) ;;
  fuzz_profile)  globs=() ;;  # tables need the selector byte: see below
  fuzz_quantity) globs=() ;;
  *) echo "FAIL: unknown fuzz target $name"; exit 1 ;;
esac
for f in "${globs[@]}"; do [ -f "$f" ] && cp -L "$f" "$work/seeds/"; done
# Tables as profile inputs: selector byte 1 (a table file), then the CSV.
if [ "$name" = fuzz_profile ]; then
  for f in "$fix"/table*.csv; do { printf '\001'; cat "$f"; } >"$work/seeds/$(basename "$f")"; done
fi
[ -d "$corpus/$name" ] && cp "$corpus/$name"/* "$work/seeds/" 2>/dev/null
n=$(find "$work/seeds" -type f | wc -l)
[ "$n" -ge 3 ] || { echo "FAIL: $name has only $n seed inputs (fixtures in $fix?)"; exit 1; }
# 1. Each seed once (libFuzzer runs file arguments and exits).
"$bin" -artifact_prefix="$work/artifacts/" "$work/seeds"/* >"$work/seeds.log" 2>&1 \
  || { echo "FAIL: $name crashed on a seed input:"; tail -30 "$work/seeds.log"; exit 1; }
# 2. A short fuzzing pass from a copy of the seeds.
cp -r "$work/seeds" "$work/corpus"
"$bin" -artifact_prefix="$work/artifacts/" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  "$work/corpus" >"$work/fuzz.log" 2>&1 \
  || { echo "FAIL: $name found a crash in $secs s:"; tail -40 "$work/fuzz.log"; ls "$work/artifacts"; exit 1; }
left=$(find "$work/tmp" -mindepth 1 | head -3)
[ -z "$left" ] || { echo "FAIL: $name left scratch files: $left"; exit 1; }
execs=$(grep -o 'Done [0-9]* runs' "$work/fuzz.log" | awk '{print $2}')
echo "$name: $n seeds ok; ${execs:-?} runs in $secs s, no crash"
