# beadpack_reference: the paper's numbers in one place (header-only, no dependencies).
#  - beadpack/reference/paper.h: Tables III-IX of Peyneau & Roux 2008 as named data and the
#    fit laws Eqs. 11, 12, 14, 17 and 20 as functions, each with its table or equation number;
#  - beadpack/reference/units.h: the reduced units (a = m = P = 1) and the packing fraction
#    of a cell.
# Used by the engine (a, m and Φ in engine/src/system.cpp, contact_kernel.cpp, measure.cpp),
# the sweep report (app/sweep_report.cpp, app/sweep_figures.cpp), render/ (the analogy
# lesson's estimates) and io/ (the LAMMPS density).
add_library(beadpack_reference INTERFACE)
target_include_directories(beadpack_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
