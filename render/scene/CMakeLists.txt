# beadpack_scene: the frame description (frame.h) and its builders (views.h, plot.h, colormap.h,
# analogy.h) — plain data and arithmetic, MuJoCo's abstract visualisation (mjv) in spirit. No GL,
# no OSMesa, no PNG, no ffmpeg, no FreeType: a target that links only this library can build
# and test frames without a context or a font (tests/test_render_frame.cpp). The GL side is
# beadpack_render (render/CMakeLists.txt), which links this library PUBLIC.
#
# The analogy view and the slider panel draw the toy model, so the toymodel layer is a hard
# dependency (it is part of the repository and the app needs it too).
if(NOT TARGET beadpack_toymodel)
  message(FATAL_ERROR "render/: beadpack_scene needs the toymodel layer; keep toymodel before render in BEADPACK_LAYERS")
endif()
add_library(beadpack_scene STATIC
  src/analogy.cpp
  src/colormap.cpp
  src/frame_builder.cpp
  src/plot.cpp
  src/views.cpp
)
target_include_directories(beadpack_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(beadpack_scene PUBLIC beadpack_engine beadpack_analysis beadpack_toymodel
                      PRIVATE beadpack_reference beadpack_warnings)
