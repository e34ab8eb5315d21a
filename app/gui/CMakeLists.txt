# beadpack-gui: the classroom GUI (GLFW + Dear ImGui) over the same engine, toy model and
# renderer as the CLI. Optional: skipped quietly when GLFW, OpenGL or Dear ImGui is missing,
# so everything else builds and tests without them.
#
# beadpack_gui_core: the lessons' simulation side without any window, GL or ImGui — the
# registry and setting parsers (lesson.cpp), the shear lessons' run (shear_sim.cpp, procedure O,
# D and S through the engine's drivers) and the worker thread (sim_thread.cpp). The GUI links
# it; tests/test_gui_core.cpp tests it headless (docs/ARCHITECTURE.md, "analysis/", the GUI paragraphs).
find_package(Threads REQUIRED)
if(TARGET beadpack_scene AND TARGET beadpack_app_common)
  add_library(beadpack_gui_core STATIC lesson.cpp shear_sim.cpp sim_thread.cpp)
  target_include_directories(beadpack_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(beadpack_gui_core PUBLIC beadpack_app_common beadpack_engine beadpack_scene Threads::Threads
                        PRIVATE beadpack_warnings)
endif()
find_package(OpenGL QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GLFW3 QUIET IMPORTED_TARGET glfw3)
endif()
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_library(IMGUI_LIBRARY imgui)
find_library(STB_LIBRARY stb)  # Debian builds imgui against the system stb_truetype / stb_rect_pack
if(NOT OpenGL_OpenGL_FOUND AND NOT OPENGL_FOUND)
  message(STATUS "beadpack-gui: OpenGL not found, GUI not built")
  return()
endif()
if(NOT TARGET PkgConfig::GLFW3)
  message(STATUS "beadpack-gui: GLFW 3 not found, GUI not built")
  return()
endif()
if(NOT IMGUI_INCLUDE_DIR OR NOT IMGUI_LIBRARY OR NOT EXISTS ${IMGUI_INCLUDE_DIR}/backends/imgui_impl_glfw.h)
  message(STATUS "beadpack-gui: Dear ImGui (with GLFW/OpenGL3 backends) not found, GUI not built")
  return()
endif()
if(NOT TARGET beadpack_scene OR NOT TARGET beadpack_render OR NOT TARGET beadpack_toymodel OR NOT TARGET beadpack_io)
  message(STATUS "beadpack-gui: needs the io, render and toymodel layers, GUI not built")
  return()
endif()
message(STATUS "beadpack-gui: building (imgui ${IMGUI_LIBRARY})")

add_executable(beadpack-gui
  main.cpp
  lesson_shear.cpp
  lesson_analogy.cpp
  lesson_slider.cpp
  lesson_collision.cpp
  lesson_replay.cpp
  lesson_friction.cpp)
target_include_directories(beadpack-gui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
# beadpack_render draws into the GLFW window's context (libGL through glfwGetProcAddress); the
# GUI links no OSMesa (tests/gui/no_osmesa.sh checks the executable).
target_link_libraries(beadpack-gui PRIVATE beadpack_gui_core beadpack_app_common beadpack_engine beadpack_reference beadpack_version beadpack_analysis beadpack_io beadpack_toymodel beadpack_scene beadpack_render beadpack_warnings
                      ${IMGUI_LIBRARY} $<$<BOOL:${STB_LIBRARY}>:${STB_LIBRARY}> PkgConfig::GLFW3 OpenGL::GL ${CMAKE_DL_LIBS} Threads::Threads
                      nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(beadpack-gui PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLFW_INCLUDE_NONE)
