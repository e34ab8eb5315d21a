# The bumpy slider toy model (paper §III E 3, Fig. 12). Standalone: no engine, GL or HDF5,
# so the CLI, the renderer and the GUI all drive the same model.
beadpack_layer_library(beadpack_toymodel
  src/profile.cpp
  src/slider.cpp
  src/experiments.cpp
  src/slider_frame.cpp)
target_link_libraries(beadpack_toymodel PRIVATE beadpack_warnings)
target_compile_features(beadpack_toymodel PUBLIC cxx_std_20)
