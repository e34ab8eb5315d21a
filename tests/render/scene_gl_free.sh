#!/usr/bin/env bash
# The frame builders' tests link only beadpack_scene (docs/ARCHITECTURE.md, "render/"): each
# executable given neither needs a GL, OSMesa, libpng or FreeType shared library nor contains
# code of beadpack_render (the GL renderer, the OSMesa context, the PNG and movie writers, the
# glyph atlas). Usage: scene_gl_free.sh EXE...
set -u
[ "$#" -gt 0 ] || { echo "usage: $0 EXE..."; exit 2; }
fail=0
for exe in "$@"; do
  [ -x "$exe" ] || { echo "FAIL: $exe is not an executable"; fail=1; continue; }
  before=$fail
  needed=$(readelf -d "$exe" | awk '/NEEDED/ {print $NF}')
  for lib in libOSMesa libGL libEGL libpng libfreetype; do
    if grep -q "^\[$lib" <<<"$needed"; then echo "FAIL: $(basename "$exe") needs $lib"; fail=1; fi
  done
  gl=$(nm -C "$exe" | grep -E 'bp::render::(GlRenderer|OffscreenContext|OffscreenRenderer|FontAtlas|MovieWriter|PngSequenceWriter|writePng|encodePng|readPng)' | head -3)
  if [ -n "$gl" ]; then echo "FAIL: $(basename "$exe") contains beadpack_render code:"; echo "$gl"; fail=1; fi
  [ "$fail" -eq "$before" ] && echo "ok: $(basename "$exe") links no GL, OSMesa, PNG or FreeType"
done
exit $fail
