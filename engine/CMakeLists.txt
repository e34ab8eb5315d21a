# beadpack_engine: the DEM physics. Links no GL, GLFW, ImGui or HDF5.
add_library(beadpack_engine STATIC
  src/cell.cpp
  src/neighbor_list.cpp
  src/system.cpp
  src/scene.cpp
  src/collision.cpp
  src/measure.cpp
  src/procedures.cpp
  src/statistics.cpp
  src/fit.cpp
  src/force_network.cpp
  src/quasistatic.cpp
)
target_include_directories(beadpack_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(beadpack_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE beadpack_warnings Eigen3::Eigen)
# sqrt without errno: lets the contact kernel's sqrt be vectorised (results are unchanged:
# IEEE sqrt either way; only the errno side effect for negative arguments is dropped).
target_compile_options(beadpack_engine PRIVATE -fno-math-errno)
