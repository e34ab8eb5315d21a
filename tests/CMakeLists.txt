# One GoogleTest executable per test_*.cpp; each links the libraries it may need.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB BEADPACK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${BEADPACK_TESTS})
  get_filename_component(name ${src} NAME_WE)
  # Tests of a layer that is not part of this build are left out (see BEADPACK_LAYERS).
  if((name MATCHES "^test_toymodel" AND NOT TARGET beadpack_toymodel) OR
     (name MATCHES "^test_(run_file|io)" AND NOT TARGET beadpack_io) OR
     (name MATCHES "^test_render" AND NOT TARGET beadpack_render))
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE beadpack_engine GTest::gtest GTest::gtest_main beadpack_warnings)
  foreach(lib beadpack_analysis beadpack_toymodel beadpack_io beadpack_render)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BEADPACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
# Command-line tests (bad input, JSON keys) live in tests/cli/*.sh, one ctest each; only
# when the app layer (the beadpack executable) is part of this build.
if(TARGET beadpack)
  file(GLOB BEADPACK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  foreach(script ${BEADPACK_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:beadpack> ${CMAKE_BINARY_DIR}/cli-tests/${name})
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# ---- LAMMPS cross-check (issue 8) -------------------------------------------------------
# tests/lammps_crosscheck.cpp compares beadpack's forces and stress with LAMMPS's on exported
# configurations. It is built and registered only when `lmp` is installed (tools/install-deps
# --dev installs the Debian package lammps): without lmp there is no such test, never a
# skipping one.
find_program(BEADPACK_LMP lmp)
if(BEADPACK_LMP AND TARGET beadpack_io AND TARGET beadpack)
  add_executable(lammps_crosscheck ${CMAKE_CURRENT_SOURCE_DIR}/lammps_crosscheck.cpp)
  target_link_libraries(lammps_crosscheck PRIVATE beadpack_engine beadpack_io GTest::gtest GTest::gtest_main
                        beadpack_warnings)
  target_compile_definitions(lammps_crosscheck PRIVATE BEADPACK_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             BEADPACK_EXE="$<TARGET_FILE:beadpack>" LMP_EXE="${BEADPACK_LMP}")
  set_target_properties(lammps_crosscheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(lammps_crosscheck beadpack)
  add_test(NAME lammps.crosscheck COMMAND lammps_crosscheck)
  set_tests_properties(lammps.crosscheck PROPERTIES TIMEOUT 300)
endif()
# ---- end of LAMMPS cross-check ----------------------------------------------------------

# ---- beadpack-gui (issue 7) ---------------------------------------------------------------
# tests/gui/*.sh run the GUI's automation flags under xvfb-run (screenshots non-blank and
# changing with a setting, bad input, no display). Registered only when the GUI is built.
if(TARGET beadpack-gui)
  file(GLOB BEADPACK_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.sh)
  foreach(script ${BEADPACK_GUI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME gui.${name} COMMAND bash ${script} $<TARGET_FILE:beadpack-gui> ${CMAKE_BINARY_DIR}/gui-tests/${name})
    set_tests_properties(gui.${name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
# ---- end of beadpack-gui ------------------------------------------------------------------
