# The render layer: three libraries (docs/ARCHITECTURE.md, "render/"), as MuJoCo separates the
# abstract scene (mjv) from the GL renderer (mjr):
#  - beadpack_scene (render/scene/): the frame description and its builders; plain data, no GL;
#  - beadpack_render (here): draws a frame with OpenGL 3.3 core in whatever context the caller
#    made current (gl_renderer.h, GL entry points through the caller's loader, with the FreeType
#    glyph atlas of font.h), PNG files (image_io.h) and movies (movie.h, ffmpeg pipe). It links
#    no GL library: beadpack-gui draws with it in its GLFW window without OSMesa;
#  - beadpack_offscreen: the one file that creates an offscreen OSMesa context
#    (osmesa_context.cpp, offscreen.h), for the CLI's frames and movies and the render tests.
#    beadpack_render and beadpack_offscreen link beadpack_scene PUBLIC: their headers take and
#    return the scene's Frame and Image.
add_subdirectory(scene)

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(beadpack_render STATIC
  src/font.cpp
  src/image_io.cpp
  src/movie.cpp
  src/gl_renderer.cpp
)
target_include_directories(beadpack_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# io: the output guard of the PNG and MP4 writers (io/output_guard.h), used only inside.
target_link_libraries(beadpack_render PUBLIC beadpack_scene
                      PRIVATE beadpack_io PNG::PNG Freetype::Freetype beadpack_warnings)

add_library(beadpack_offscreen STATIC src/osmesa_context.cpp)
target_link_libraries(beadpack_offscreen PUBLIC beadpack_render PRIVATE beadpack_warnings)
if(TARGET PkgConfig::OSMESA)
  target_link_libraries(beadpack_offscreen PRIVATE PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
  target_include_directories(beadpack_offscreen PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(beadpack_offscreen PRIVATE ${OSMESA_LIBRARY})
endif()

# Frame-time benchmark (docs/benchmarks.md, "Rendering").
add_executable(beadpack-render-bench bench/render_bench.cpp)
target_link_libraries(beadpack-render-bench PRIVATE beadpack_scene beadpack_offscreen beadpack_warnings)
