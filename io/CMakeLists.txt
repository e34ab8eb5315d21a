# beadpack_io: HDF5 run files laid out after H5MD 1.1. The only library that links HDF5.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json REQUIRED)
beadpack_layer_library(beadpack_io
  src/hdf5_util.cpp
  src/run_file.cpp
  src/lammps.cpp
  src/export.cpp
  src/output_guard.cpp
)
# The io headers include no HDF5 header; the HDF5 include path is public only so that
# tests/test_run_file.cpp can craft foreign HDF5 files with the C API.
target_include_directories(beadpack_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_compile_definitions(beadpack_io PUBLIC ${HDF5_DEFINITIONS})
# beadpack_version is public so that every front end over io (the CLI, the GUI) reads the one
# version string (beadpack/version.h, configured by the top-level CMakeLists.txt).
target_link_libraries(beadpack_io PUBLIC beadpack_engine beadpack_version ${HDF5_C_LIBRARIES}
                                  PRIVATE beadpack_reference nlohmann_json::nlohmann_json beadpack_warnings)
