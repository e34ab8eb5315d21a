# beadpack_render: frames and movies. Two parts:
#  - the frame description and its builders (frame.h, views.h, colormap.h): plain data, no GL,
#    tested without a context;
#  - the GL renderer (gl_renderer.h), which assumes a current OpenGL 3.3 core context from any
#    source, and the one file that creates an offscreen OSMesa context (osmesa_context.cpp).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(beadpack_render STATIC
  scene/src/analogy.cpp
  scene/src/colormap.cpp
  scene/src/frame_builder.cpp
  scene/src/plot.cpp
  scene/src/views.cpp
  src/font.cpp
  src/image_io.cpp
  src/movie.cpp
  src/gl_renderer.cpp
  src/osmesa_context.cpp
)
target_include_directories(beadpack_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/scene/include)
target_link_libraries(beadpack_render PUBLIC beadpack_engine beadpack_io beadpack_analysis PRIVATE beadpack_reference PNG::PNG Freetype::Freetype beadpack_warnings)
if(TARGET PkgConfig::OSMESA)
  target_link_libraries(beadpack_render PRIVATE PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
  target_include_directories(beadpack_render PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(beadpack_render PRIVATE ${OSMESA_LIBRARY})
endif()
if(TARGET beadpack_toymodel)
  target_link_libraries(beadpack_render PUBLIC beadpack_toymodel)
  target_compile_definitions(beadpack_render PUBLIC BEADPACK_RENDER_HAVE_TOYMODEL=1)
endif()

# Frame-time benchmark (docs/benchmarks.md, "Rendering").
add_executable(beadpack-render-bench bench/render_bench.cpp)
target_link_libraries(beadpack-render-bench PRIVATE beadpack_render beadpack_warnings)
