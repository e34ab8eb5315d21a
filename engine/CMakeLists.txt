# beadpack_engine: the DEM physics. Links no GL, GLFW, ImGui or HDF5.
beadpack_layer_library(beadpack_engine
  src/cell.cpp
  src/neighbor_list.cpp
  src/system.cpp
  src/contact_kernel.cpp
  src/gear_kernel.cpp
  src/scene.cpp
  src/collision.cpp
  src/measure.cpp
  src/procedures.cpp
  src/statistics.cpp
  src/fit.cpp
  src/force_network.cpp
  src/quasistatic.cpp
  src/run_description.cpp
)
find_package(Eigen3 REQUIRED NO_MODULE)
# Google Highway (Debian libhwy-dev): the contact kernel and the Gear passes are compiled for AVX-512,
# AVX2 and SSE4 in one portable binary and dispatched at run time (src/contact_kernel.cpp,
# src/gear_kernel.cpp, include/beadpack/simd.h).
find_package(hwy REQUIRED)
target_link_libraries(beadpack_engine PUBLIC OpenMP::OpenMP_CXX beadpack_reference PRIVATE beadpack_warnings Eigen3::Eigen hwy::hwy)
# sqrt without errno: lets the contact kernel's sqrt be vectorised (results are unchanged:
# IEEE sqrt either way; only the errno side effect for negative arguments is dropped).
# No contraction into FMA: the SIMD paths (compiled with FMA available) must round exactly as
# the scalar reference does on baseline x86-64, which has no FMA.
target_compile_options(beadpack_engine PRIVATE -fno-math-errno -ffp-contract=off)
# The kernel's 4-wide helpers are inline per target; GCC's note about the 32-byte vector ABI
# on the SSE4 target concerns calls that never happen.
set_source_files_properties(src/contact_kernel.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
