// The end of a run command (prepare, shear, static, quasistatic): its summary stored in the
// run file, the file written, then the summary on stdout — JSON with --json, else the command's
// own text (docs/cli.md: every command prints one JSON object with --json).
#pragma once

#include <nlohmann/json.hpp>

#include "cli.h"
#include "run_common.h"

namespace bp::app {

/// j stored as the run's /results and the run file written through ckpt (its final
/// checkpoint); then j printed on stdout if `json`, else printText() (the text summary).
template <class PrintText>
void finishRun(io::RunData& run, Checkpointer& ckpt, const nlohmann::json& j, bool json, PrintText&& printText) {
  run.resultsJson = j.dump();
  ckpt.write(run);
  if (json)
    cli::printJson(j);
  else
    printText();
}

}  // namespace bp::app
