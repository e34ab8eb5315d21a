# One GoogleTest executable per test_*.cpp; each links the libraries it may need.
find_package(GTest REQUIRED)
include(GoogleTest)
# The sanitizer build (make asan, -O1 with ASan + UBSan) runs the same tests 2-5× slower than the
# release build; their time limits scale with it (docs/exit-codes.md "Sanitizers").
if(BEADPACK_SANITIZE)
  set(BEADPACK_TIMEOUT_SCALE 3)
else()
  set(BEADPACK_TIMEOUT_SCALE 1)
endif()
math(EXPR BEADPACK_UNIT_TIMEOUT "300 * ${BEADPACK_TIMEOUT_SCALE}")
file(GLOB BEADPACK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The frame builders' tests link the GL-free scene library only (with the header-only paper
# numbers of snapshot_fixture.h): no GL, OSMesa, PNG or FreeType, no context needed — the point
# of the render layer's split (docs/ARCHITECTURE.md, "render/"); render.scene_gl_free checks it.
set(BEADPACK_SCENE_TESTS test_render_frame test_render_analogy)
foreach(src ${BEADPACK_TESTS})
  get_filename_component(name ${src} NAME_WE)
  # Tests of a layer that is not part of this build are left out (see BEADPACK_LAYERS).
  if((name MATCHES "^test_toymodel" AND NOT TARGET beadpack_toymodel) OR
     (name MATCHES "^test_(run_file|io)" AND NOT TARGET beadpack_io) OR
     (name IN_LIST BEADPACK_SCENE_TESTS AND NOT TARGET beadpack_scene) OR
     (name MATCHES "^test_render" AND NOT name IN_LIST BEADPACK_SCENE_TESTS AND NOT TARGET beadpack_render) OR
     (name MATCHES "^test_run_(analysis|description)$" AND NOT TARGET beadpack_app_common) OR
     (name MATCHES "^test_gui" AND NOT TARGET beadpack_gui_core))
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE beadpack_engine GTest::gtest GTest::gtest_main beadpack_warnings)
  if(name IN_LIST BEADPACK_SCENE_TESTS)
    target_link_libraries(${name} PRIVATE beadpack_scene beadpack_reference)
  else()
    foreach(lib beadpack_reference beadpack_analysis beadpack_toymodel beadpack_io beadpack_render beadpack_offscreen)
      if(TARGET ${lib})
        target_link_libraries(${name} PRIVATE ${lib})
      endif()
    endforeach()
  endif()
  # The run analysis is tested with its app edge (RunData adapter, toJson, cli::InputError); the
  # run description with its CLI groups and presets.
  if(name MATCHES "^test_run_(analysis|description)$" AND TARGET beadpack_app_common)
    target_link_libraries(${name} PRIVATE beadpack_app_common)
  endif()
  # The GUI's simulation side, headless (app/gui/CMakeLists.txt, beadpack_gui_core).
  if(name MATCHES "^test_gui")
    target_link_libraries(${name} PRIVATE beadpack_gui_core)
  endif()
  target_compile_definitions(${name} PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BEADPACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${BEADPACK_UNIT_TIMEOUT} LABELS unit)
endforeach()
if(TARGET beadpack_scene)
  set(BEADPACK_SCENE_TEST_FILES "")
  foreach(name ${BEADPACK_SCENE_TESTS})
    list(APPEND BEADPACK_SCENE_TEST_FILES $<TARGET_FILE:${name}>)
  endforeach()
  add_test(NAME render.scene_gl_free COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/scene_gl_free.sh ${BEADPACK_SCENE_TEST_FILES})
  set_tests_properties(render.scene_gl_free PROPERTIES TIMEOUT 60 LABELS unit)
endif()
# Command-line tests (bad input, JSON keys) live in tests/cli/*.sh, one ctest each; only
# when the app layer (the beadpack executable) is part of this build.
if(TARGET beadpack)
  file(GLOB BEADPACK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  list(FILTER BEADPACK_CLI_TESTS EXCLUDE REGEX "/common\\.sh$")  # sourced by the others
  foreach(script ${BEADPACK_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:beadpack> ${CMAKE_BINARY_DIR}/cli-tests/${name})
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# ---- LAMMPS cross-check (docs/lammps.md) -------------------------------------------------
# tests/lammps_crosscheck.cpp compares beadpack's forces and stress with LAMMPS's on exported
# configurations. It is built and registered only when `lmp` is installed (tools/install-deps
# --dev installs the Debian package lammps): without lmp there is no such test, never a
# skipping one.
find_program(BEADPACK_LMP lmp)
if(BEADPACK_LMP AND TARGET beadpack_io AND TARGET beadpack)
  add_executable(lammps_crosscheck ${CMAKE_CURRENT_SOURCE_DIR}/lammps_crosscheck.cpp)
  target_link_libraries(lammps_crosscheck PRIVATE beadpack_engine beadpack_io beadpack_reference GTest::gtest GTest::gtest_main
                        beadpack_warnings)
  target_compile_definitions(lammps_crosscheck PRIVATE BEADPACK_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             BEADPACK_EXE="$<TARGET_FILE:beadpack>" LMP_EXE="${BEADPACK_LMP}")
  set_target_properties(lammps_crosscheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(lammps_crosscheck beadpack)
  add_test(NAME lammps.crosscheck COMMAND lammps_crosscheck)
  set_tests_properties(lammps.crosscheck PROPERTIES TIMEOUT 300)
  # The round trip measures LAMMPS's own stress (docs/lammps.md, "Round trip"): tests/lammps/roundtrip.sh.
  add_test(NAME lammps.roundtrip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/roundtrip.sh $<TARGET_FILE:beadpack>
           ${BEADPACK_LMP} ${CMAKE_BINARY_DIR}/lammps-roundtrip)
  set_tests_properties(lammps.roundtrip PROPERTIES TIMEOUT 300)
endif()
# ---- end of LAMMPS cross-check ----------------------------------------------------------

# ---- beadpack-gui (docs/gui.md) -------------------------------------------------------------
# tests/gui/*.sh run the GUI's automation flags under xvfb-run (screenshots non-blank and
# changing with a setting, bad input, no display). Registered only when the GUI is built.
if(TARGET beadpack-gui)
  file(GLOB BEADPACK_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.sh)
  foreach(script ${BEADPACK_GUI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME gui.${name} COMMAND bash ${script} $<TARGET_FILE:beadpack-gui> ${CMAKE_BINARY_DIR}/gui-tests/${name}
             $<TARGET_FILE:beadpack>)
    set_tests_properties(gui.${name} PROPERTIES TIMEOUT 420)
  endforeach()
  # gui.static packs 256 beads (procedure O, ~45 s on a loaded 2-core machine) before its S checks.
  set_tests_properties(gui.static PROPERTIES TIMEOUT 720)
endif()
# ---- end of beadpack-gui ------------------------------------------------------------------

# ---- docs/examples ----------------------------------------------------------------------------
# docs/examples/read_run.py, quoted by docs/interop.md, run on a fresh run file. Registered only
# when python3 can import h5py, numpy and matplotlib (tools/install-deps --dev installs them):
# without them there is no such test, never a skipping one.
find_program(BEADPACK_PYTHON3_PATH python3)
# beadpack_find_python(VAR "import a, b"): VAR = the first python3 (PATH, then the system's,
# where the Debian packages go) that can run the import, or "".
function(beadpack_find_python out imports)
  set(found "")
  foreach(py ${BEADPACK_PYTHON3_PATH} /usr/bin/python3)
    if(NOT found AND EXISTS ${py})
      execute_process(COMMAND ${py} -c "${imports}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(found ${py})
      endif()
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()
beadpack_find_python(BEADPACK_PY_DOCS "import h5py, numpy, matplotlib")
if(BEADPACK_PY_DOCS AND TARGET beadpack)
  add_test(NAME docs.read_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/read_run.sh $<TARGET_FILE:beadpack>
           ${BEADPACK_PY_DOCS} ${PROJECT_SOURCE_DIR}/docs/examples/read_run.py ${CMAKE_BINARY_DIR}/docs-tests/read_run)
  set_tests_properties(docs.read_run PROPERTIES TIMEOUT 300)
endif()
# tests/interop/viewers.sh: VTK's XML reader (ParaView's) and ASE's extxyz reader open the exports;
# registered only when a python3 has vtk and ase (install-deps --dev: python3-vtk9 python3-ase).
beadpack_find_python(BEADPACK_PY_VIEWERS "import vtk, ase, numpy")
if(BEADPACK_PY_VIEWERS AND TARGET beadpack)
  add_test(NAME interop.viewers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/viewers.sh $<TARGET_FILE:beadpack>
           ${BEADPACK_PY_VIEWERS} ${CMAKE_BINARY_DIR}/interop-tests/viewers)
  set_tests_properties(interop.viewers PROPERTIES TIMEOUT 300)
endif()
# ---- end of docs/examples -----------------------------------------------------------------
# ---- bad-input corpus (docs/exit-codes.md) ----------------------------------------------------
# tests/badinput/cases.txt run by run_corpus.py (label badinput): every command and the GUI
# against bad flags, numbers, files, outputs, locks and full disks; exit code, one-line
# message, no signal, no hang, no partial output, fixtures unchanged (docs/exit-codes.md).
if(TARGET beadpack AND TARGET beadpack_io)
  add_executable(badinput_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/badinput/make_fixtures.cpp)
  target_link_libraries(badinput_fixtures PRIVATE beadpack_io beadpack_warnings)
  set_target_properties(badinput_fixtures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(BEADPACK_BADINPUT_GUI "")
  if(TARGET beadpack-gui)
    set(BEADPACK_BADINPUT_GUI "$<TARGET_FILE:beadpack-gui>")
  endif()
  add_test(NAME badinput.corpus
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/badinput/run_corpus.py --beadpack $<TARGET_FILE:beadpack>
                   --gui "${BEADPACK_BADINPUT_GUI}" --helper $<TARGET_FILE:badinput_fixtures>
                   --cases ${CMAKE_CURRENT_SOURCE_DIR}/badinput/cases.txt --work ${CMAKE_BINARY_DIR}/badinput)
  math(EXPR BEADPACK_CORPUS_TIMEOUT "600 * ${BEADPACK_TIMEOUT_SCALE}")
  set_tests_properties(badinput.corpus PROPERTIES LABELS badinput TIMEOUT ${BEADPACK_CORPUS_TIMEOUT})
endif()
# ---- end of bad-input corpus --------------------------------------------------------------
