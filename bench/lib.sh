# Shared by the bench/validate-*.sh scripts (source it).
# run NAME COMMAND...: runs COMMAND --json once (skipped if OUT/NAME.json exists), keeping
# its JSON output plus the command line and the wall time in OUT/NAME.json. Exit code 3
# (e.g. a packing that did not equilibrate) is recorded, not fatal.
# Needs $out set.
run() {  # name, command...
  local name="$1"; shift
  if [ -s "$out/$name.json" ]; then echo "skip $name (done)"; return; fi
  echo "run  $name: $*"
  local t0=$(date +%s.%N)
  "$@" --json > "$out/$name.tmp" || { rc=$?; [ $rc -eq 3 ] || { echo "FAILED rc=$rc: $name"; return $rc; }; }
  local t1=$(date +%s.%N)
  stamp_json "$out/$name.tmp" "$out/$name.json" "$t0" "$t1" _wall_seconds "$*"
}

# stamp_json TMP JSON T0 T1 KEY COMMAND: the JSON in TMP plus "_command" (COMMAND with its
# program named beadpack) and KEY = T1 - T0 (seconds), written to JSON; TMP is removed.
stamp_json() {
  python3 - "$@" <<'PY'
import json, sys
tmp, dst, t0, t1, key, command = sys.argv[1:7]
d = json.load(open(tmp))
d["_command"] = command.replace(command.split()[0], "beadpack", 1)
d[key] = float(t1) - float(t0)
json.dump(d, open(dst, "w"), indent=1)
PY
  rm -f "$1"
}
