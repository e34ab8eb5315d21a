// Procedure Q (athermal quasistatic shear): the energy is the potential of the forces, FIRE
// reaches procedure O's tolerances, an elastic step is reversible and stiffens in the right sense,
// and a longer run shows the sawtooth (elastic rises, sudden drops).
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "packing_fixture.h"
#include "beadpack/procedures.h"
#include "beadpack/quasistatic.h"
#include "beadpack/analysis/stress_drops.h"

using namespace bp;

namespace {
// A procedure-O packing (cached per (n, seed): assembling is the slow part).
const System& packing(uint32_t n, uint64_t seed) {
  static std::deque<std::pair<std::pair<uint32_t, uint64_t>, System>> cache;  // stable references
  for (auto& [key, sys] : cache)
    if (key.first == n && key.second == seed) return sys;
  cache.emplace_back(std::make_pair(n, seed), fixture::assembledPacking(n, seed));
  return cache.back().second;
}

System copyOf(const System& s) { return System(s.def(), s.state()); }

double energyAt(System& sys, StaticConfiguration q) {
  applyStatic(sys, q);
  return elasticEnergy(sys);
}
}  // namespace

TEST(ProcedureQ, ForcesAreMinusTheEnergyGradient) {
  System sys = copyOf(packing(100, 3));
  StaticConfiguration q = staticConfiguration(sys);
  affineShear(q, 2e-3);  // load the packing: forces well away from zero
  applyStatic(sys, q);
  const std::vector<Vec3> F = sys.forces();
  double fmax = 0;
  for (const Vec3& f : F) fmax = std::max(fmax, norm(f));
  ASSERT_GT(fmax, 1e-2);
  const double eps = 1e-6;
  int checked = 0;
  for (uint32_t i = 0; i < sys.size(); i += 7) {
    for (int a = 0; a < 3; ++a) {
      StaticConfiguration p = q, m = q;
      p.positions[i][a] += eps;
      m.positions[i][a] -= eps;
      const double dUdx = (energyAt(sys, p) - energyAt(sys, m)) / (2 * eps);
      EXPECT_NEAR(-dUdx, F[i][a], 1e-5 * fmax + 1e-7) << "bead " << i << " axis " << a;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(ProcedureQ, CellForceIsMinusTheEnthalpyDerivativeInL2) {
  System sys = copyOf(packing(100, 3));
  StaticConfiguration q = staticConfiguration(sys);
  affineShear(q, 2e-3);
  const double sigma22 = 1.3;  // away from the packing's σ22 = 1: a non-zero generalised force
  applyStatic(sys, q);
  const double Fc = cellForce(sys, sigma22);
  auto H = [&](double L2) {
    StaticConfiguration s = q;
    const double k = L2 / q.cell.L[1];
    for (Vec3& r : s.positions) r[1] *= k;  // scaled positions and Δ fixed
    s.cell.L[1] = L2;
    return energyAt(sys, s) + sigma22 * s.cell.volume();
  };
  const double h = 1e-6 * q.cell.L[1];
  const double dHdL2 = (H(q.cell.L[1] + h) - H(q.cell.L[1] - h)) / (2 * h);
  EXPECT_GT(std::abs(Fc), 1.0);
  EXPECT_NEAR(-dHdL2, Fc, 1e-5 * std::abs(Fc));
}

TEST(ProcedureQ, FireReachesProcedureOTolerances) {
  System sys = copyOf(packing(100, 3));
  StaticConfiguration q = staticConfiguration(sys);
  affineShear(q, 2e-3);
  EquilibriumCriteria crit;
  MinimizeResult m = minimizeEnthalpy(sys, q, 1.0, crit, FireDef{}, 200000);
  ASSERT_TRUE(m.converged) << m.failure;
  EXPECT_GT(m.iterations, 10u);
  EXPECT_LT(sys.observables().maxNetForce, crit.force);
  EXPECT_LT(std::abs(sys.observables().stress.yy - 1.0), crit.stress);
  // A budget too small is reported, not accepted.
  StaticConfiguration q2 = staticConfiguration(sys);
  affineShear(q2, 2e-3);
  MinimizeResult m2 = minimizeEnthalpy(sys, q2, 1.0, crit, FireDef{}, 5);
  EXPECT_FALSE(m2.converged);
  EXPECT_FALSE(m2.failure.empty());
}

TEST(ProcedureQ, SmallElasticStepIsReversibleAndStiffensInTheShearSense) {
  System sys = copyOf(packing(100, 3));
  QuasistaticDef d;
  // Tolerances far below procedure O's, so that what is tested is reversibility, not the
  // spread of states that meet a 1e-4 tolerance.
  d.criteria.force = 1e-9;
  d.criteria.stress = 1e-9;
  QuasistaticDriver drv(sys, d);
  QuasistaticStep s0 = drv.relax();
  ASSERT_TRUE(s0.min.converged) << s0.min.failure;
  StaticConfiguration q0 = staticConfiguration(sys);
  const double mu0 = s0.sample.mu;
  const double dg = 1e-5;
  // Affine response, then relaxed response.
  StaticConfiguration q = q0;
  affineShear(q, dg);
  applyStatic(sys, q);
  const double muAffine = -sys.observables().stress.xy / sys.observables().stress.yy;
  MinimizeResult m = minimizeEnthalpy(sys, q, 1.0, d.criteria, d.fire, d.maxIterations);
  ASSERT_TRUE(m.converged) << m.failure;
  const double muRelaxed = -sys.observables().stress.xy / sys.observables().stress.yy;
  EXPECT_GT(muAffine - mu0, 0.0);             // σ12 more negative: μ rises under positive shear
  EXPECT_GT(muRelaxed - mu0, 0.0);            // still a rise once relaxed (elastic)
  EXPECT_LT(muRelaxed - mu0, muAffine - mu0);  // relaxation can only lower it
  // Back by -Δγ: the same equilibrium (positions and μ).
  affineShear(q, -dg);
  m = minimizeEnthalpy(sys, q, 1.0, d.criteria, d.fire, d.maxIterations);
  ASSERT_TRUE(m.converged) << m.failure;
  const double muBack = -sys.observables().stress.xy / sys.observables().stress.yy;
  EXPECT_NEAR(muBack, mu0, 1e-3 * (muRelaxed - mu0));
  PeriodicCell c = q.cell;
  double dmax = 0;
  for (uint32_t i = 0; i < sys.size(); ++i) {
    Vec3 dr = q.positions[i] - q0.positions[i];
    c.minimumImage(dr);
    dmax = std::max(dmax, norm(dr));
  }
  EXPECT_LT(dmax, 1e-6);
  EXPECT_NEAR(q.cell.L[1], q0.cell.L[1], 1e-9 * q0.cell.L[1]);
}

TEST(ProcedureQ, StressStrainCurveIsASawtooth) {
  System sys = copyOf(packing(100, 5));
  QuasistaticDef d;
  d.strainStep = 1e-3;
  d.targetStrain = 0.15;
  QuasistaticDriver drv(sys, d);
  std::vector<QuasistaticStep> steps{drv.relax()};
  drv.advance(100000, [&](const QuasistaticStep& s) {
    steps.push_back(s);
    return true;
  });
  EXPECT_TRUE(drv.done());
  ASSERT_EQ(steps.size(), 151u);
  std::vector<double> strain, mu, U, moved;
  int rises = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    EXPECT_TRUE(steps[k].min.converged) << "step " << k << ": " << steps[k].min.failure;
    EXPECT_LT(std::abs(steps[k].sample.stress.yy - 1.0), 1e-4);
    strain.push_back(steps[k].strain);
    mu.push_back(steps[k].sample.mu);
    U.push_back(steps[k].energy);
    moved.push_back(steps[k].moved);
    if (k > 0 && mu[k] > mu[k - 1]) ++rises;
  }
  EXPECT_NEAR(strain.back(), 0.15, 1e-9);
  auto drops = analysis::detectStressDrops({.mu = mu, .strain = strain, .energy = U, .moved = moved},
                                          analysis::fixedStepRule(1e-3));
  EXPECT_GE(drops.size(), 2u);   // plastic events
  EXPECT_GT(rises, 75);          // mostly elastic loading between them
  double muMean = 0;
  for (size_t k = 50; k < mu.size(); ++k) muMean += mu[k] / double(mu.size() - 50);
  EXPECT_GT(muMean, 0.03);       // a shear strength in the imposed sense
  for (const analysis::StressDrop& s : drops) {
    EXPECT_GT(s.dmu, 1e-3);
    EXPECT_GT(s.end, s.begin);
  }
  // A drop rearranges beads: at least one event moved some beyond the threshold.
  uint32_t maxMoved = 0;
  for (const analysis::StressDrop& s : drops) maxMoved = std::max(maxMoved, s.moved);
  EXPECT_GT(maxMoved, 0u);
}

