# beadpack_reference: the paper's numbers in one place (header-only, no dependencies).
#  - beadpack/reference/paper.h: Tables III-IX of Peyneau & Roux 2008 as named data and the
#    fit laws Eqs. 11, 12, 14, 17 and 20 as functions, each with its table or equation number;
#  - beadpack/reference/units.h: the reduced units (a = m = P = 1) and the packing fraction
#    of a cell.
# Used by the sweep report (app/cmd_sweep_*.cpp), render/ (the analogy lesson's estimates) and
# io/ (the LAMMPS density and Φ of an imported snapshot). The engine keeps its own private
# copies of a, m, P (engine/src/system.cpp); tests/test_reference.cpp checks they agree.
add_library(beadpack_reference INTERFACE)
target_include_directories(beadpack_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
