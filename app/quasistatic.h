// Procedure Q's command-line limits (docs/exit-codes.md, "Numbers"), shared by `beadpack quasistatic`
// (cmd_quasistatic.cpp) and `beadpack sweep --quasistatic` (cmd_sweep.cpp): one definition.
#pragma once

#include <string>

#include "beadpack/analysis/run_analysis.h"
#include "beadpack/run_description.h"

namespace bp::app {

/// The largest strain step Δγ a quasistatic run accepts, the upper bound of parameter
/// strain_step (beadpack/run_description.h): a step must stay small next to the yield strain
/// μ0* P / G ≈ 3e-3 (docs/validation.md, "Procedure Q").
inline const double kQuasistaticMaxStrainStep = parameterRange("strain_step")->hi;

/// The strain from which a procedure-Q run is averaged when no window is given: the analysis
/// layer's rule (analysis/run_analysis.h), one definition for analyze, quasistatic, sweep, render.
using analysis::qWindowStart;

/// Throws cli::InputError "FLAG must be in (0, 0.01] (a quasistatic step is small)" unless
/// 0 < dgamma <= kQuasistaticMaxStrainStep (NaN included).
void requireQuasistaticStrainStep(double dgamma, const std::string& flag);

}  // namespace bp::app
