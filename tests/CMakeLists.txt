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
  foreach(lib beadpack_toymodel beadpack_io beadpack_render)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE BEADPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BEADPACK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
# Command-line tests (bad input, JSON keys) live in tests/cli/*.sh, one ctest each.
file(GLOB BEADPACK_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${BEADPACK_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:beadpack> ${CMAKE_BINARY_DIR}/cli-tests/${name})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endforeach()

