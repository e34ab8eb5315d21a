// reference/: the paper's tables and fit laws (beadpack/reference/paper.h) agree with each
// other the way the paper says they do — a check on their transcription — and the Φ of a
// cell (units.h, the engine's) is N π a³ / (6 Ω) to the last bit.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/reference/paper.h"
#include "beadpack/reference/units.h"
#include "beadpack/scene.h"
#include "beadpack/system.h"

using namespace bp;
namespace ref = bp::reference;

// The engine's Φ is units.h's (System::packingFraction calls units::packingFraction): the
// value of N π a³ / (6 Ω) with a = 1, to the last bit, and the Φ the scenes were built at.
TEST(Units, PackingFractionOfACell) {
  SystemDef def;
  for (double phi : {0.05, 0.2, 0.35}) {
    const Configuration cfg = randomGas(257, phi, 3);
    System sys(def, cfg.cell, cfg.positions);
    EXPECT_EQ(sys.packingFraction(), double(sys.size()) * M_PI / (6.0 * sys.cell().volume()));
    EXPECT_NEAR(sys.packingFraction(), phi, 1e-12);
  }
  const Configuration fcc = fccLattice(3, 0.99);  // dense: Φ = π/(3√2) / 0.99³
  System sys(def, fcc.cell, fcc.positions);
  EXPECT_EQ(sys.packingFraction(), double(sys.size()) * M_PI / (6.0 * sys.cell().volume()));
  EXPECT_NEAR(sys.packingFraction(), M_PI / (3 * std::sqrt(2.0)) / (0.99 * 0.99 * 0.99), 1e-12);
  EXPECT_NEAR(units::kDensity * M_PI / 6.0, 1.0, 1e-15);  // m = ρ π a³ / 6 = 1
}

// Table V's Eq. 12 reproduces Table III's μ* in the range the paper fitted (I ≤ 0.01), for
// both stiffness levels, within a few error bars of the fit.
TEST(Paper, Eq12WithTableVReproducesTableIII) {
  for (int k = 0; k < 2; ++k)
    for (const auto& t : ref::kTable3) {
      if (t.inertia > ref::kFitMaxInertia) continue;
      const double mu = k == 0 ? t.mu1 : t.mu2;
      EXPECT_NEAR(ref::eq12Mu(t.inertia, ref::kTable5[k]), mu, 0.01) << "k " << k << " I " << t.inertia;
    }
  // φ0* = atan μ0 (Table V, κ1) in degrees.
  EXPECT_NEAR(std::atan(ref::kTable5[0].p0) * 180 / M_PI, ref::kFrictionAngle0, ref::kFrictionAngle0Err);
}

// Table VI's Eq. 17 gives Table IV's Φ at N = 4000 (κ1) within ~1e-3 for I ≤ 0.01.
TEST(Paper, Eq17WithTableVIReproducesTableIV) {
  int used = 0;
  for (const auto& t : ref::kTable4)
    if (t.n == ref::kTable3N && t.inertia <= ref::kFitMaxInertia) {
      EXPECT_NEAR(ref::eq17Phi(t.inertia, ref::kTable6[0]), t.phi, 1.5e-3) << "I " << t.inertia;
      ++used;
    }
  EXPECT_EQ(used, 3);
}

// Eq. 20 against Table VII: each size within 3 deviations (the paper's fit of those points).
TEST(Paper, Eq20FitsTableVII) {
  for (const auto& t : ref::kTable7)
    EXPECT_NEAR(ref::eq20StaticFriction(t.n), t.mu, 3 * t.sd) << "N " << t.n;
}

// Eq. 11 and Eqs. 14-15 against Table IV's I = 3.2e-5 column (κ1).
TEST(Paper, SizeLawsFitTableIV) {
  for (const auto& t : ref::kTable4)
    if (std::abs(t.inertia / ref::kEq11Inertia - 1) < 1e-9) {
      EXPECT_NEAR(ref::eq11RelativeFluctuation(t.n), t.dmu, 0.05) << "N " << t.n;
      EXPECT_NEAR(ref::eq14Phi(t.n), t.phi, 1e-3) << "N " << t.n;
    }
}

// Table VIII: each row is a distribution (percent summing to 100 within the rounding).
TEST(Paper, TableVIIIRowsAreDistributions) {
  auto sum = [](const double (&p)[11]) {
    double s = 0;
    for (double x : p) s += x;
    return s;
  };
  for (const auto& t : ref::kTable8) EXPECT_NEAR(sum(t.p), 100.0, 0.6) << "I " << t.inertia;
  for (const auto& p : ref::kTable8Static) EXPECT_NEAR(sum(p), 100.0, 0.6);
  // z falls with I (Fig. 13): the quasistatic rows are the best connected.
  for (size_t i = 0; i + 1 < std::size(ref::kTable8); ++i)
    EXPECT_LT(ref::coordination(ref::kTable8[i].p), ref::coordination(ref::kTable8[i + 1].p));
}
