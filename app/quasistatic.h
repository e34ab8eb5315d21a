// Procedure Q's command-line limits (issue 17, "Bad input"), shared by `beadpack quasistatic`
// (cmd_quasistatic.cpp) and `beadpack sweep --quasistatic` (cmd_sweep.cpp): one definition.
#pragma once

#include <algorithm>
#include <string>

namespace bp::app {

/// The largest strain step Δγ a quasistatic run accepts: a step must stay small next to the
/// yield strain μ0* P / G ≈ 3e-3 (docs/validation.md, "Procedure Q").
constexpr double kQuasistaticMaxStrainStep = 0.01;

/// The strain from which a procedure-Q run is averaged when no window is given (the sweep's
/// I = 0 point, the analogy view's μ_D): min(0.2, 0.4 × the strain reached) — the window of
/// docs/validation.md's Q runs (γ ≥ 0.2 of 0.5), kept inside short runs. A fixed window, not
/// a detection: analyze's steady-part detector is made for procedure D's long, noisy series.
/// Less 1e-9, so that the row at that strain (accumulated step by step in floating point) is in.
inline double qWindowStart(double strainReached) { return std::min(0.2, 0.4 * strainReached) - 1e-9; }

/// Throws cli::InputError "FLAG must be in (0, 0.01] (a quasistatic step is small)" unless
/// 0 < dgamma <= kQuasistaticMaxStrainStep (NaN included).
void requireQuasistaticStrainStep(double dgamma, const std::string& flag);

}  // namespace bp::app
