# Google Benchmark microbenchmarks of the engine kernels (docs/benchmarks.md). Built with
#   cmake --preset bench   (or -DBEADPACK_BENCHMARKS=ON), run build-bench/bin/beadpack-micro.
find_package(benchmark REQUIRED)
add_executable(beadpack-micro micro_engine.cpp)
target_link_libraries(beadpack-micro PRIVATE beadpack_engine benchmark::benchmark)
set_target_properties(beadpack-micro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Every contact-kernel path on this CPU, interleaved rounds, CPU time (docs/benchmarks.md).
add_executable(beadpack-simd-paths simd_paths.cpp)
target_link_libraries(beadpack-simd-paths PRIVATE beadpack_engine)
set_target_properties(beadpack-simd-paths PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
