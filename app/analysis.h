// The steady-state analysis behind `beadpack analyze` as a function, for `beadpack sweep`
// and `beadpack report`: averages with blocking error bars (procedure D, or an imported
// run), or the state of a packing; and the microstructure of the stored configurations.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "beadpack/io/run_file.h"

namespace bp::app {

struct AnalysisOptions {
  double fromStrain = -1;  ///< start of the steady part (< 0: detected)
  int forceBins = 20;      ///< bins of the force distribution
  double forceMax = 5.0;   ///< upper end of the force histogram [<F_N>]
  bool microstructure = true;  ///< also analyse the snapshots (force distribution, fabric, bond order)
  double dropThreshold = 1e-4; ///< procedure Q: a step whose μ falls by more than this is plastic
};

/// The JSON document `beadpack analyze --json` prints. `file` is only reported and used in
/// messages. Throws cli::InputError when the run has too few samples.
nlohmann::json analyzeRun(const io::RunData& run, const std::string& file, const AnalysisOptions& o = {});

}  // namespace bp::app
