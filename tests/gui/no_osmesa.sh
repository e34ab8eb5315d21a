#!/usr/bin/env bash
# beadpack-gui draws with the GL renderer into its GLFW window and links no OSMesa: the render
# layer keeps the OSMesa context in its own library, beadpack_offscreen (docs/ARCHITECTURE.md,
# "render/"), which only the CLI, the render tests and the render benchmark link. Checked on
# the executable's dynamic section, against the CLI beside it, which must need OSMesa (so the
# check itself can fail).
#   no_osmesa.sh GUI SCRATCH [BEADPACK]
set -u
gui="$1"
cli="${3:-$(dirname "$gui")/beadpack}"
command -v readelf >/dev/null || { echo "FAIL: readelf not installed (binutils)"; exit 1; }
needed() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'; }
fail=0
if needed "$gui" | grep -qi osmesa; then echo "FAIL: beadpack-gui needs OSMesa: $(needed "$gui" | tr '\n' ' ')"; fail=1; fi
needed "$gui" | grep -qE '^libGL(X)?\.so|^libOpenGL\.so' || { echo "FAIL: beadpack-gui does not need libGL: $(needed "$gui" | tr '\n' ' ')"; fail=1; }
if [ -x "$cli" ]; then
  needed "$cli" | grep -qi osmesa || { echo "FAIL: the CLI beside it does not need OSMesa either (check broken?)"; fail=1; }
fi
[ $fail -eq 0 ] && echo "no_osmesa: beadpack-gui needs $(needed "$gui" | grep -E 'GL|glfw' | tr '\n' ' ')"
exit $fail
