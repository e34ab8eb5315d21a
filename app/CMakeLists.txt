# The beadpack command line. Each cmd_*.cpp adds one subcommand (see cli.h).
# Needs the engine, io and toymodel layers; the render layer is optional (without it, i.e.
# render left out of BEADPACK_LAYERS, the CLI is built without `render`/`demo` and the report's
# figures). cmd_render.cpp, cmd_demo.cpp and live_render.cpp build frames with beadpack_scene and
# draw, encode and write them with beadpack_render in beadpack_offscreen's OSMesa context
# (docs/ARCHITECTURE.md, "render/").
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
file(GLOB BEADPACK_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(APPEND BEADPACK_CMD_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/live_render.cpp)
set(BEADPACK_RENDER_COMMANDS cmd_render.cpp cmd_demo.cpp live_render.cpp)
if(NOT TARGET beadpack_render)
  foreach(f ${BEADPACK_RENDER_COMMANDS})
    list(REMOVE_ITEM BEADPACK_CMD_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
endif()
# sweep_*.cpp: the folder, report tables and figures of `sweep`/`report` (cmd_sweep.cpp).
# The pieces beadpack and beadpack-gui share (option parsing and checks, run-file analysis,
# presets), compiled once for both.
add_library(beadpack_app_common STATIC cli.cpp run_common.cpp presets.cpp analysis.cpp)
target_include_directories(beadpack_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack_app_common PUBLIC beadpack_engine beadpack_analysis beadpack_io beadpack_toymodel
                      beadpack_reference beadpack_version nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
                      PRIVATE beadpack_warnings)
target_compile_definitions(beadpack_app_common PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(beadpack main.cpp report_figures.cpp
               sweep_folder.cpp sweep_report.cpp sweep_figures.cpp ${BEADPACK_CMD_SOURCES})
target_include_directories(beadpack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack PRIVATE beadpack_app_common beadpack_warnings)
target_compile_definitions(beadpack PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET beadpack_render)
  target_link_libraries(beadpack PRIVATE beadpack_scene beadpack_render beadpack_offscreen)
  target_compile_definitions(beadpack PRIVATE BEADPACK_WITH_RENDER=1)
endif()
if(BEADPACK_GUI)
  add_subdirectory(gui)  # beadpack-gui (docs/gui.md); skipped quietly without GLFW/OpenGL/ImGui
endif()
