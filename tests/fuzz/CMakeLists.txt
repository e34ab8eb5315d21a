# libFuzzer targets (docs/exit-codes.md "Fuzzing", tests/fuzz/README.md). Built only in a fuzz build:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DBEADPACK_FUZZ=ON     (or: make fuzz)
# where every library is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt) and each target links libFuzzer's main. The ctests fuzz.<target> are
# registered here only, so a build without clang has no fuzz test at all (never a skip).
set(BEADPACK_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined)
set(BEADPACK_FUZZ_TARGETS "")
function(beadpack_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app)
  target_link_options(${name} PRIVATE ${BEADPACK_FUZZ_FLAGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set(BEADPACK_FUZZ_TARGETS ${BEADPACK_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 QUIET)
beadpack_fuzz_target(fuzz_preset fuzz_preset.cpp ${PROJECT_SOURCE_DIR}/app/presets.cpp ${PROJECT_SOURCE_DIR}/app/cli.cpp)
# The option checks and the preset reader check run-description parameters (their ranges are
# the engine's, beadpack/run_description.h).
target_link_libraries(fuzz_preset PRIVATE beadpack_engine tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
beadpack_fuzz_target(fuzz_quantity fuzz_quantity.cpp ${PROJECT_SOURCE_DIR}/app/cli.cpp)
target_link_libraries(fuzz_quantity PRIVATE beadpack_engine nlohmann_json::nlohmann_json)
beadpack_fuzz_target(fuzz_dump fuzz_dump.cpp)
target_link_libraries(fuzz_dump PRIVATE beadpack_io beadpack_engine)
beadpack_fuzz_target(fuzz_runfile fuzz_runfile.cpp)
target_link_libraries(fuzz_runfile PRIVATE beadpack_io beadpack_engine)
beadpack_fuzz_target(fuzz_profile fuzz_profile.cpp)
target_link_libraries(fuzz_profile PRIVATE beadpack_toymodel)
# The fixtures are made by a beadpack binary: this build's (instrumented, a long compile), or a
# normal build's when given (make fuzz passes build/'s: only the fuzz targets compile here).
set(BEADPACK_FUZZ_BEADPACK "" CACHE FILEPATH "beadpack binary that makes the fuzz fixtures (default: this build's)")
set(BEADPACK_FUZZ_FIXTURE_HELPER "" CACHE FILEPATH "badinput_fixtures binary (default: this build's)")
set(fuzz_deps ${BEADPACK_FUZZ_TARGETS})
if(BEADPACK_FUZZ_BEADPACK AND BEADPACK_FUZZ_FIXTURE_HELPER)
  set(fixture_bp ${BEADPACK_FUZZ_BEADPACK})
  set(fixture_helper ${BEADPACK_FUZZ_FIXTURE_HELPER})
else()
  set(fixture_bp $<TARGET_FILE:beadpack>)
  set(fixture_helper $<TARGET_FILE:badinput_fixtures>)
  list(APPEND fuzz_deps beadpack badinput_fixtures)
endif()
add_custom_target(fuzz_all DEPENDS ${fuzz_deps})

# Smoke (ctest -L fuzz): the bad-input fixtures (tests/badinput/make_fixtures.sh, made once by
# fuzz.fixtures with this build's beadpack) and the seed inputs of tests/fuzz/corpus are run
# through each target once, then each target fuzzes for BEADPACK_FUZZ_SMOKE_SECONDS (5 targets
# × 8 s ≤ 60 s, docs/exit-codes.md). Any crash, sanitizer report or broken invariant fails the test.
set(BEADPACK_FUZZ_SMOKE_SECONDS 8 CACHE STRING "Seconds each fuzz target runs in the ctest smoke")
set(fix ${CMAKE_BINARY_DIR}/fuzz-fixtures)
add_test(NAME fuzz.fixtures COMMAND bash ${PROJECT_SOURCE_DIR}/tests/badinput/make_fixtures.sh
         ${fixture_bp} ${fixture_helper} ${fix})
set_tests_properties(fuzz.fixtures PROPERTIES FIXTURES_SETUP fuzz_fixtures LABELS fuzz TIMEOUT 300)
foreach(t ${BEADPACK_FUZZ_TARGETS})
  add_test(NAME fuzz.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:${t}> ${t}
           ${fix} ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_BINARY_DIR}/fuzz-work/${t} ${BEADPACK_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz.${t} PROPERTIES FIXTURES_REQUIRED fuzz_fixtures LABELS fuzz TIMEOUT 300)
endforeach()
