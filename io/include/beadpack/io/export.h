// Exports of snapshots for external viewers (docs/interop.md): VTK XML for ParaView,
// extended XYZ and LAMMPS custom dumps for OVITO (and ASE, and beadpack import-lammps).
//
// Every format carries, per bead (by bead id): position, radius a/2, velocity v, the
// non-affine velocity v − γ̇ (x2 − L2/2) e1 (nonAffineVelocity), the number of force-carrying
// contacts (F_N > kForceCarryingThreshold, so that their mean is the series' z) and the rattler
// flag (no force-carrying contact: the beads counted in p0). The force network (VTK only) is
// one line per contact with F_N > 0, split at the faces it crosses by splitPeriodicSegment as
// in the renderer's force view, with F_N and f = F_N/⟨F_N⟩ (⟨F_N⟩ over the same contacts).
// All of it comes from ForceNetwork (beadpack/force_network.h), the renderer's analysis. A
// snapshot without velocities (an import of a dump without vx vy vz) is written without the
// velocity fields, not with zeros.
//
// Geometry: beadpack's primary cell is the rectangle [0, L1) x [0, L2) x [0, L3) holding the
// wrapped beads; its lattice of images has the vectors (L1, 0, 0), (Δ, L2, 0), (0, 0, L3). The
// VTK cell file draws the rectangle (Δ in its field data); XYZ's Lattice and the dump's
// triclinic box give the lattice vectors (tilt xy = Δ as stored, not reduced).
//
// VTK files: XML version 1.0, header_type UInt64, Float64 reals. Encoding raw: data arrays in
// one <AppendedData encoding="raw"> block (each: UInt64 byte count, then the values in native
// byte order, declared in byte_order) — compact and read by ParaView/VTK, but not well-formed
// XML past the '_' marker. Encoding ascii: inline values with 17 significant digits.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "beadpack/force_network.h"
#include "beadpack/measure.h"

namespace bp::io {

enum class VtkEncoding { Raw, Ascii };

/// A piece of a force-chain line: from a to b inside the primary cell, of contact `contact`
/// (index into ForceNetwork::contacts).
struct ForceSegment {
  Vec3 a{}, b{};
  size_t contact = 0;
};
/// The contacts with F_N > 0, each split at the cell faces (splitPeriodicSegment).
std::vector<ForceSegment> forceSegments(const Snapshot& snap, const ForceNetwork& net);

/// beads_K.vtu: an UnstructuredGrid of N points (one vertex cell each) with point data id,
/// radius, velocity, nonaffine_velocity, contacts, rattler, mean_f; field data TimeValue,
/// strain, step, lees_edwards_offset, shear_rate.
void writeVtkBeads(std::ostream& out, const Snapshot& snap, const ForceNetwork& net, VtkEncoding enc);
/// forces_K.vtu: an UnstructuredGrid of 2 points per segment and one line cell per segment
/// with cell data F_N, f, bead_i, bead_j; field data as the beads' plus mean_force, contacts.
void writeVtkForces(std::ostream& out, const Snapshot& snap, const ForceNetwork& net,
                    const std::vector<ForceSegment>& segments, VtkEncoding enc);
/// cell_K.vtu: the primary cell [0, L] as one hexahedron (8 points), field data as the beads'.
void writeVtkCell(std::ostream& out, const Snapshot& snap, VtkEncoding enc);

/// One dataset of a ParaView collection (.pvd): its time and file name (relative).
struct PvdEntry {
  double time = 0, strain = 0;
  std::string file;
};
/// A .pvd collection; timestep = time (the strain is in each file's field data and in a comment).
void writePvd(std::ostream& out, const std::vector<PvdEntry>& entries);

/// One extended-XYZ frame: N, then Lattice="L1 0 0 Δ L2 0 0 0 L3" Origin="0 0 0" pbc="T T T"
/// Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3:nonaffine_velo:R:3:contacts:I:1:rattler:I:1
/// Time= Strain= Step= lees_edwards_offset= shear_rate=, then one line per bead (species X)
/// by bead id, reals with 17 significant digits.
void writeExtxyzFrame(std::ostream& out, const Snapshot& snap, const ForceNetwork& net);

/// One LAMMPS custom-dump frame (ITEM: TIME, TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS xy xz yz
/// pp pp pp, ATOMS id type radius x y z vx vy vz contacts rattler), ids = bead id + 1, reals with
/// 17 significant digits, the box with 21 (long doubles). xlo = ylo = zlo = 0 and xy = Δ; the
/// bound that carries the tilt (xhi_bound = L1 + Δ when Δ > 0) is the long-double sum, which
/// readLammpsDump parses and subtracts in long double: L1 comes back bit-exactly (docs/interop.md).
void writeLammpsDumpFrame(std::ostream& out, const Snapshot& snap, const ForceNetwork& net);

}  // namespace bp::io
