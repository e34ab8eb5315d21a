# beadpack_analysis: measurements built on engine snapshots and series that are not physics of
# the step (the coarse-grained velocity field, shear localization, the run analysis behind
# `beadpack analyze`). No GL, no HDF5, no JSON: the layer between the engine and io/render/app
# (docs/ARCHITECTURE.md).
beadpack_layer_library(beadpack_analysis
  src/velocity_field.cpp
  src/localization.cpp
  src/run_analysis.cpp
  src/stress_drops.cpp
)
target_link_libraries(beadpack_analysis PUBLIC beadpack_engine PRIVATE beadpack_warnings)
