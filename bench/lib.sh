# Shared by the bench/validate-*.sh scripts (source it; needs $out set).
# run NAME COMMAND...: runs COMMAND --json once (skipped if OUT/NAME.json exists), keeping
# its JSON output plus the command line and the wall time in OUT/NAME.json. Exit code 3
# (e.g. a packing that did not equilibrate) is recorded, not fatal.
run() {  # name, command...
  local name="$1"; shift
  if [ -s "$out/$name.json" ]; then echo "skip $name (done)"; return; fi
  echo "run  $name: $*"
  local t0=$(date +%s.%N)
  "$@" --json > "$out/$name.tmp" || { rc=$?; [ $rc -eq 3 ] || { echo "FAILED rc=$rc: $name"; return $rc; }; }
  local t1=$(date +%s.%N)
  python3 - "$out/$name.tmp" "$out/$name.json" "$t0" "$t1" "$*" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["_command"] = sys.argv[5].replace(sys.argv[5].split()[0], "beadpack", 1)
d["_wall_seconds"] = float(sys.argv[4]) - float(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"), indent=1)
PY
  rm -f "$out/$name.tmp"
}
