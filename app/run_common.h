// Shared plumbing of the commands that run procedures: parameters ↔ engine definitions,
// stop signals, periodic atomic checkpoints.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "beadpack/io/output_guard.h"
#include "beadpack/io/run_file.h"
#include "beadpack/system.h"
#include "beadpack/version.h"
#include "cli.h"

namespace bp::app {

/// The throughput assumed for a first time estimate, before a run has measured its own
/// [particle-steps/s per thread]: half the single-thread rate of docs/benchmarks.md (16 M at
/// N = 4000), for a machine shared with other jobs. `shear` and `sweep` (its --rate default)
/// start from it and replace it with the measured rate as the run goes.
inline constexpr double kFirstEstimateRate = 8e6;

using bp::kVersion;  // beadpack/version.h: the one version string, from CMake

/// The description of a new packing (procedure O) with the packing commands' defaults
/// (`prepare`, `sweep`): the run description's, except κ = κ1 (reference::kKappa1, the
/// paper's main series) and procedure O's step budget (docs/cli.md, "Defaults").
RunDescription packingDescription();

/// Installs SIGINT/SIGTERM handlers that only set a flag; stopRequested() reads it.
void installStopHandler();
bool stopRequested();

/// Reads a run file, turning io::FileError into cli::InputError (exit 2, one line).
io::RunData readRunOrFail(const std::string& path);

/// The output guard of every command that writes (io/output_guard.h), called before any work:
/// refuses an empty path, a device/FIFO/folder, an output that is one of `inputs`, a folder
/// that cannot take a new file; then locks the output (a second writer gets exit 2 naming the
/// holder's pid). The lock is held until the returned object is destroyed.
[[nodiscard]] io::OutputLock guardOutput(const std::string& path, const std::vector<std::string>& inputs = {});

/// guardOutput's checks without the lock (outputs written once at the end by short commands).
void requireOutputFolder(const std::string& path, const std::vector<std::string>& inputs = {});

/// Writes `run` to `path` atomically when `interval` seconds have passed since the last
/// write (or always with force = true).
class Checkpointer {
 public:
  Checkpointer(std::string path, double intervalSeconds)
      : path_(std::move(path)), interval_(intervalSeconds), last_(std::chrono::steady_clock::now()) {}
  bool due() const;
  void write(const io::RunData& run);
  /// The progress callback's tail: when due, store the system's state in run and write it;
  /// then false if a stop was requested (SIGINT/SIGTERM), true to go on.
  bool checkpointAndContinue(io::RunData& run, const System& s);
  /// The same with the state to store given by `state` (procedure Q: its strain and step count).
  bool checkpointAndContinue(io::RunData& run, const std::function<SystemState()>& state);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double interval_;
  std::chrono::steady_clock::time_point last_;
};

/// True for a procedure-O file with a checkpoint whose results say it equilibrated.
bool isEquilibratedPacking(const io::RunData& d);

/// The first checks of a command that starts a run from a packing (shear, quasistatic,
/// static): a packing file (or --resume) and -o are given.
void requirePackingAndOutput(const std::string& input, const std::string& output);

/// A new run of `procedure` from the packing file `input`: the packing's parameters and state,
/// with the procedure, threads, source and version set. The packing must be an equilibrated
/// procedure-O state (cli::InputError otherwise), unless `force` (any state with a
/// checkpoint); `canForce`: the message names --force.
io::RunData runFromPacking(const std::string& input, const std::string& procedure, int threads, bool force = false,
                           bool canForce = false);

/// μ_stat of a finished procedure-S run file; cli::InputError if the file is not an S run
/// or did not reach τ_max.
double staticFrictionOf(const std::string& path);

/// The JSON summary of a packing or a state (phi, z, z*, rattlers, p_n, stress, fabric).
nlohmann::json stateSummary(const Sample& s);

}  // namespace bp::app
