// The report of a sweep folder (app/sweep.h): the finished points averaged over seeds, the
// fits of Eqs. 12 and 17 per N, and the figures built from them. Tables in sweep_report.cpp,
// figures in sweep_figures.cpp; the paper's values come from beadpack/reference/paper.h.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "beadpack/fit.h"
#include "report_figures.h"
#include "sweep.h"

namespace bp::app::sweep {

/// One (N, I) of the sweep, averaged over its seeds.
struct Row {
  unsigned n = 0;
  double inertia = 0;
  int seeds = 0;
  double mu = 0, muErr = 0, phi = 0, phiErr = 0, z = 0, zErr = 0, f12 = 0, f12Err = 0, f1122 = 0, f1122Err = 0,
         f33 = 0, f33Err = 0, dmu = 0, mu100 = 0, dphi = 0, strain = 0, steadyFrom = 0, wall = 0;
  bool steady = true;
  std::vector<double> pn;
  double steps = 0;
  // Procedure Q (--quasistatic): the I = 0 row (inertia 0), its minimiser and stress drops.
  bool q = false;
  double dgamma = 0;
  double notConverged = 0, qSteps = 0;        // summed over seeds (whole runs)
  double iterElastic = 0, iterPlastic = 0;    // FIRE iterations per step, whole runs, seed mean
  double drops = 0, dropsPerStrain = 0, dropDmu = 0;  // in the window: count (sum), per unit strain, mean Δμ
};

/// A procedure-S run on one packing.
struct StaticPoint { unsigned n; unsigned long long seed; double mu; bool complete; };

/// Everything the report reads from the folder.
struct Collected {
  nlohmann::json manifest;
  double kappa = 0, zeta = 0;
  std::vector<Row> rows;             // procedure D: by N then I ascending
  std::vector<Row> qrows;            // procedure Q (I = 0), by N
  std::vector<std::string> pending;  // points not finished
  std::vector<StaticPoint> statics;
  std::map<std::string, nlohmann::json> packings;
  double wallTotal = 0, stepsTotal = 0;
  double qWallTotal = 0;  // wall time of the Q runs' last sessions
};

/// The fits of one N: Eq. 12 (μ*), Eq. 17 (Φ) and the F12 power law, on the points `why` names.
struct FitOut {
  bool ok = false;
  fit::FitResult mu;
  fit::InversePowerLawFit phi;
  fit::FitResult f12;
  std::string why;
  double lo = 0, hi = 0;  // the fitted I range
  // The same laws with the Q point as a data point at I = 0, where Eq. 12 is μ0 and Eq. 17 Φ0
  // (fitWithQ in sweep_report.cpp); qOk false without a Q row for this N.
  bool qOk = false;
  fit::FitResult muQ;
  fit::InversePowerLawFit phiQ;
  std::string qWhy;
  double qLo = 0, qHi = 0;  // the D inertia range of the fit with Q
};
using FitsByN = std::map<unsigned, FitOut>;

/// The paper's stiffness level (0: κ1, 1: κ2; reference::kKappa) nearest to κ (in log κ).
int paperKappa(double kappa);
/// "κ1 = 39000" or "κ2 = 8400".
std::string kappaName(int k);
/// v as "<mantissa>e<exponent>" (5e-4, 3.2e-5): how the report's prose writes small numbers.
std::string expText(double v);

/// The Q row of size n, or nullptr.
const Row* qRowOf(const Collected& C, unsigned n);

/// Figs. 6, 8, 13, 16 (and 7 with several sizes, 10 with static runs) as PNGs in `dir`;
/// empty without finished points. `fits` holds an entry for every N of C.rows.
std::vector<Figure> reportFigures(const fs::path& dir, const Collected& C, const FitsByN& fits);

}  // namespace bp::app::sweep
