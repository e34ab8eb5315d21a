// Run files: HDF5 laid out after H5MD 1.1. The io layer is the only code that links HDF5.
//
// A run lives in memory as RunData and is written whole, atomically (PATH.tmp, fsync,
// rename), at each checkpoint: the file under its final name is always complete, so a
// run killed at any moment (SIGKILL included) leaves its last checkpoint readable.
//
// Layout (schema_version 1):
//   /                          attrs: schema_version (int), beadpack_version (string), kind
//   /h5md                      attrs: version = [1, 1]; groups author (name), creator (name, version)
//   /particles/all/box         attrs: dimension = 3, boundary = ["periodic"] x 3
//   /particles/all/box/edges/{step, time, value[F][3]}
//   /particles/all/box/lees_edwards_offset/{step, time, value[F]}   (Δ along axis 1)
//   /particles/all/box/lees_edwards_rate/{step, time, value[F]}     (dΔ/dt)
//   /particles/all/box/edge_rates/{step, time, value[F][3]}
//   /particles/all/position/{step, time, value[F][N][3]}
//   /particles/all/velocity/{step, time, value[F][N][3]}
//   /particles/all/strain/{step, time, value[F]}
//   /observables/<name>/{step, time, value[T] or value[T][k]}   one per Sample field
//   /observables/<column>/{step, time, value[T]}  extra per-row columns (RunData::columns), named in
//                                attr /observables/extra_columns (procedure Q: iterations, energy, ...)
//   /observables/increments/...  procedure S: the same fields, one row per equilibrated τ,
//                                plus /observables/increments/tau/value[K]
//   /parameters                attrs: the run description (bp::forEachStoredField)
//   /checkpoint                the SystemState (gear arrays, edges, offset, list state, control)
//   /procedure_s               procedure S only (absent in older files): attrs of the driver
//                              (tau_step, pressure, max_steps_per_increment, check_every,
//                              max_tau, max_strain_per_increment, flow_strain,
//                              crystal_threshold, k, increment_open, increment_start_step,
//                              increment_start_strain, finished) and one row per finished
//                              increment: tau, steps (uint64), strain_start, strain_end,
//                              equilibrated, flowed, crystallised (uint8), fcc, hcp; attr
//                              failure (one string per row)
//   /results                   attr json: the command's JSON summary (string)
//
// Details (io/src/run_file.cpp):
//   - step is int64, time and all real values IEEE double (native bits, so a checkpoint
//     restores bit-identically); within one group of elements (particles/all, observables,
//     observables/increments) step and time are stored once and hard-linked (H5MD §time).
//   - Observable names (Sample field → group): strain, stress[T][6], mu, phi, z,
//     z_backbone, pn[T][13], fluct_energy, kinetic_energy, fabric[T][6], L[T][3], offset,
//     shear_rate, max_net_force, contacts (uint64). Tensors carry attr components =
//     ["xx", "yy", "zz", "xy", "xz", "yz"] (axes 1, 2, 3 = x, y, z).
//   - particles/all/velocity is omitted when the snapshots carry no velocities.
//   - /parameters attrs: the RunDescription fields under their schema keys, in the order of
//     bp::forEachStoredField (uint32 n, uint64 seed and budget, int32 threads, uint8
//     clamp_tensile, strings, doubles); the last four are optional on reading.
//   - /checkpoint: attrs n, time, dt, strain, steps, rebuilds, list_edges[3], list_offset,
//     list_max_disp2; datasets id[n] (uint32), gear[12][n] (rows as SystemState::gear),
//     edges[3][4], offset[4], list_positions[3][n or 0]; group control with attrs
//     stress_controlled[3] (uint8), target_stress[3], shear ("none", "rate", "stress"),
//     shear_rate, shear_stress.
//   - Strings are fixed-length, NUL-terminated UTF-8 (kept out of the unchecksummed
//     global heap, so a damaged file cannot crash the reader there).
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "beadpack/measure.h"
#include "beadpack/procedures.h"
#include "beadpack/run_description.h"
#include "beadpack/system.h"

namespace bp::io {

inline constexpr int kSchemaVersion = 1;

/// A file that cannot be used: missing, not HDF5, truncated, not a beadpack run file,
/// missing a required group, or of another schema version. what() is one line naming it.
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Everything that defines a run is the run description (beadpack/run_description.h),
/// stored as the attributes of /parameters under the keys of bp::forEachStoredField.
using bp::RunDescription;

/// A run in memory.
struct RunData {
  RunDescription params;             ///< /parameters
  std::vector<Sample> series;          ///< /observables time series
  std::vector<Snapshot> snapshots;     ///< /particles/all frames
  std::vector<Sample> increments;      ///< procedure S: state at each equilibrated τ
  std::vector<double> incrementTau;    ///< τ of each increment [P]
  std::optional<SystemState> checkpoint;  ///< /checkpoint: full integrator state
  /// Procedure S: the driver's settings and state (with `checkpoint`, all a resume needs)
  /// and the record of every increment, equilibrated or not (/procedure_s).
  struct StaticProgress {
    StaticDef def;
    StaticDriverState state;
  };
  std::optional<StaticProgress> staticProgress;
  std::string resultsJson;             ///< /results: JSON summary, "" if none
  /// Extra per-row columns of the series (name → one value per series row), stored as
  /// /observables/<name> (sharing the series' step and time) and listed in the attribute
  /// /observables/extra_columns; e.g. procedure Q's minimiser iterations. Files without the
  /// attribute (older ones, other procedures) read with no columns.
  std::map<std::string, std::vector<double>> columns;
};

/// Writes the whole run to `path` atomically (path + ".tmp", fsync, rename). Throws
/// FileError if the folder does not exist or the write fails; never leaves a partial file
/// under `path`.
void writeRunFile(const std::string& path, const RunData& run);

/// "" when every number of the run's state is finite and in range (parameters: κ, ζ, δ, M,
/// skin, P > 0 and finite; checkpoint and snapshots: finite positions, velocities, Gear
/// derivatives, edges L > 0, offset, Δt > 0), else one line naming the first bad value.
/// readUsableRunFile refuses such a file (FileError); writers use it to keep the last good
/// file. (readRunFile itself stores and restores any bit pattern.)
std::string nonFiniteIn(const RunData& run);

/// Reads and validates a run file. Throws FileError (one line: path and reason) for a
/// missing, non-HDF5, truncated or foreign file, a missing required group or a different
/// schema version.
RunData readRunFile(const std::string& path);

/// readRunFile, then nonFiniteIn: what every command uses to load an input (a NaN, inf, 1e308
/// position, a zero time step or cell edge is a FileError naming it).
RunData readUsableRunFile(const std::string& path);

/// What a run file holds, read without its particle frames (for `beadpack info`).
struct RunSummary {
  int schemaVersion = 0;
  std::string beadpackVersion;  ///< root attribute: the beadpack that wrote the file
  RunDescription params;
  size_t seriesRows = 0;        ///< rows of /observables
  size_t snapshots = 0;         ///< frames of /particles/all
  size_t increments = 0;        ///< rows of /observables/increments
  double seriesStrain[2] = {0, 0};    ///< min, max strain over the series (if any)
  double snapshotStrain[2] = {0, 0};  ///< min, max strain over the snapshots (if any)
  double incrementTau[2] = {0, 0};    ///< min, max τ over the increments (if any)
  bool hasCheckpoint = false;
  uint64_t checkpointStep = 0;
  double checkpointTime = 0, checkpointStrain = 0;
  std::string resultsJson;      ///< "" if none
};

/// Reads and validates everything except the particle frames' values (their shapes are
/// still checked). Throws FileError like readRunFile.
RunSummary summarizeRunFile(const std::string& path);

/// A few lines saying what a file holds (for `beadpack info`).
std::string describeRunFile(const std::string& path);

}  // namespace bp::io
