// The paper's fits used by the GUI's friction-law lesson (app/gui/paper_fits.h) agree with
// the paper's own data points they fit: Eq. 12 (Table V) against Table III's μ* at N = 4000
// for I ≤ 0.01 (the paper notes Eq. 12 is less accurate above), Eq. 17 (Table VI) against
// Table IV's Φ at N = 4000 (κ1). A wrong digit in a coefficient moves these by more than the
// tolerances (about half of Table V's error on μ0*, and 2.5× Table VI's on Φ0 for I ≤ 0.01).
#include <gtest/gtest.h>

#include "../app/gui/paper_fits.h"

namespace bp::gui::paper {

TEST(PaperFits, Eq12MatchesTableIIIAtLowI) {
  struct Row { double inertia, mu1, mu2; };
  for (const Row& r : {Row{5.6e-4, 0.1250, 0.1225}, Row{5.6e-3, 0.1571, 0.1554}}) {
    EXPECT_NEAR(frictionEq12(r.inertia, kKappa1), r.mu1, 0.002) << "I = " << r.inertia;
    EXPECT_NEAR(frictionEq12(r.inertia, kKappa2), r.mu2, 0.002) << "I = " << r.inertia;
  }
  // μ* → μ0* ≠ 0 as I → 0: the lesson's first claim.
  EXPECT_NEAR(frictionEq12(1e-12, kKappa1), 0.101, 1e-3);
}

TEST(PaperFits, Eq17MatchesTableIVAtKappa1) {
  struct Row { double inertia, phi, tol; };
  for (const Row& r : {Row{3.2e-5, 0.6387, 5e-4}, Row{3.2e-4, 0.6368, 5e-4}, Row{3.2e-3, 0.6323, 5e-4},
                       Row{3.2e-2, 0.6200, 1.5e-3}})  // above I = 0.01 the fit is looser
    EXPECT_NEAR(packingFractionEq17(r.inertia, kKappa1), r.phi, r.tol) << "I = " << r.inertia;
  // Φ falls with I and tends to Φ0 as I → 0: the second claim.
  EXPECT_GT(packingFractionEq17(1e-3, kKappa2), packingFractionEq17(1e-1, kKappa2));
  EXPECT_NEAR(packingFractionEq17(1e-12, kKappa2), 0.6405, 1e-4);
}

TEST(PaperFits, StiffnessLevelAndIsotropicFraction) {
  EXPECT_EQ(kappaLevel(39000), 0);
  EXPECT_EQ(kappaLevel(8400), 1);
  EXPECT_EQ(kappaLevel(1000), 1);
  EXPECT_EQ(kappaLevel(1e5), 0);
  // docs/validation.md, procedure O: 0.6357 at N = 1372, 0.6330 at N = 500.
  EXPECT_NEAR(isotropicPackingFraction(1372), 0.6357, 1e-4);
  EXPECT_NEAR(isotropicPackingFraction(500), 0.6330, 1e-4);
}

}  // namespace bp::gui::paper
