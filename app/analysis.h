// The steady-state analysis behind `beadpack analyze`, at the app edge: the analysis layer's
// view of a run file's data (analysisInput), the analysis with the CLI's error type
// (analyzeRun), and the JSON document `beadpack analyze --json` prints (toJson). The numbers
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

}  // namespace bp::app
