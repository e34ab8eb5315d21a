cmake_minimum_required(VERSION 3.20)
project(beadpack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(BEADPACK_WERROR "Treat warnings as errors" OFF)
option(BEADPACK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BEADPACK_GUI "Build beadpack-gui when GLFW and OpenGL are found" ON)
option(BEADPACK_BENCHMARKS "Build the Google Benchmark microbenchmarks in bench/" OFF)
option(BEADPACK_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(BEADPACK_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang; make fuzz)" OFF)

add_library(beadpack_warnings INTERFACE)
target_compile_options(beadpack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas
  $<$<BOOL:${BEADPACK_WERROR}>:-Werror>)
if(BEADPACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BEADPACK_FUZZ)
  # Every library instrumented for libFuzzer (coverage) and ASan + UBSan; the fuzz targets
  # link libFuzzer's main (tests/fuzz/CMakeLists.txt). clang only: GCC has no libFuzzer.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BEADPACK_FUZZ needs clang: CC=clang CXX=clang++ cmake -S . -B build-fuzz -DBEADPACK_FUZZ=ON "
                        "(tools/install-deps --fuzz installs clang and libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BEADPACK_NATIVE)
  add_compile_options(-march=native)
endif()
# Release: -O3 without -ffast-math (the engine relies on IEEE semantics for determinism).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)

# One version string: project(... VERSION) configured into beadpack/version.h (bp::kVersion).
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/beadpack/version.h @ONLY)
add_library(beadpack_version INTERFACE)
target_include_directories(beadpack_version INTERFACE ${CMAKE_BINARY_DIR}/generated)

# A layer's static library: its sources, its public headers in include/ and private ones in src/.
function(beadpack_layer_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endfunction()

# The paper's tables and fit laws, and the reduced units (header-only, no dependencies).
add_subdirectory(reference)
set(BEADPACK_FUZZ_ENGINE "" CACHE FILEPATH
    "Fuzz build: link this GCC-built libbeadpack_engine.a instead of compiling the engine with clang")
if(BEADPACK_FUZZ AND BEADPACK_FUZZ_ENGINE)
  # The engine's contact kernel uses GCC vector builtins (__builtin_shuffle) that clang lacks;
  # the fuzz targets exercise the readers above it, so a normal build's engine (uninstrumented)
  # is linked as it is (make fuzz passes build/engine/libbeadpack_engine.a).
  find_package(hwy REQUIRED)
  add_library(beadpack_engine STATIC IMPORTED GLOBAL)
  set_target_properties(beadpack_engine PROPERTIES IMPORTED_LOCATION ${BEADPACK_FUZZ_ENGINE}
                        INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/engine/include
                        INTERFACE_LINK_LIBRARIES "OpenMP::OpenMP_CXX;hwy::hwy;beadpack_reference")
else()
  add_subdirectory(engine)
endif()
# The analysis layer (engine only, no GL/HDF5/JSON): velocity field, localization, the run analysis.
add_subdirectory(analysis)
# Layers above the engine; each is added when present (they are built up issue by issue).
set(BEADPACK_LAYERS "toymodel;io;render;app" CACHE STRING "Layers above the engine to build (when present)")
foreach(layer ${BEADPACK_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(BEADPACK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BEADPACK_BENCHMARKS)
  add_subdirectory(bench)
endif()
