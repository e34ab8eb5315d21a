// The steady-state analysis behind `beadpack analyze`, at the app edge: the analysis layer's
// view of a run file's data (analysisInput), the analysis with the CLI's error type
// (analyzeRun), and the JSON document `beadpack analyze --json` prints (toJson) and its
// inverse (analysisFromJson). The numbers
// are computed in analysis/ (beadpack/analysis/run_analysis.h); callers read its typed fields.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "beadpack/analysis/run_analysis.h"
#include "beadpack/io/run_file.h"

namespace bp::app {

using AnalysisOptions = analysis::RunAnalysisOptions;

/// The analysis layer's view of `run` (no copy of the series or snapshots: `run` must outlive
/// it). `file` names the run in error messages.
analysis::RunInput analysisInput(const io::RunData& run, const std::string& file);

/// analysis::analyzeRun on a run file's data. Throws cli::InputError (one line naming `file`)
/// when the run has too few samples or holds no state.
analysis::RunAnalysis analyzeRun(const io::RunData& run, const std::string& file, const AnalysisOptions& o = {});

/// The JSON document `beadpack analyze --json` prints; `file` is only reported.
nlohmann::json toJson(const analysis::RunAnalysis& a, const std::string& file);

/// The inverse of toJson: the typed analysis such a document holds (a sweep reads its cached
/// analysis/NAME.json files with it). It reads the parts of a sheared, procedure-Q or
/// procedure-S run (steady, microstructure, quasistatic, statics); a packing's state summary
/// is not read back (`state` stays empty: its fabric is stored as differences). Numbers that
/// toJson wrote as null (NaN) read as NaN. Keys it does not know are ignored (the sweep adds
/// its own, with a leading '_'). Throws cli::InputError naming `what` if a key is missing or
/// of the wrong type.
analysis::RunAnalysis analysisFromJson(const nlohmann::json& j, const std::string& what);

}  // namespace bp::app
