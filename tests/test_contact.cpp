// Contact law (Eqs. 1-3) and the binary collision: forces, stiffness, restitution.
#include <gtest/gtest.h>

#include <cmath>

#include "beadpack/collision.h"
#include "beadpack/contact.h"

using namespace bp;

TEST(Contact, HertzForceAndStiffnessMatchFormulas) {
  MaterialDef m;
  m.stiffnessNumber = 39000;
  m.viscousDamping = 0.0;
  ContactLaw law(m);
  const double E = std::pow(39000.0, 1.5);
  for (double h : {1e-6, 1e-4, 3e-3}) {
    EXPECT_NEAR(law.elasticForce(h), E / 3.0 * std::pow(h, 1.5), 1e-12 * E * std::pow(h, 1.5));
    EXPECT_NEAR(law.tangentStiffness(h), E / 2.0 * std::sqrt(h), 1e-12 * E);
    // K_N = dF/dh, by central difference.
    const double dh = h * 1e-5;
    const double num = (law.elasticForce(h + dh) - law.elasticForce(h - dh)) / (2 * dh);
    EXPECT_NEAR(law.tangentStiffness(h), num, 1e-6 * num);
    // Eq. 2's second form: K_N from the force.
    EXPECT_NEAR(law.tangentStiffnessAtForce(law.elasticForce(h)), law.tangentStiffness(h),
                1e-10 * law.tangentStiffness(h));
  }
  EXPECT_EQ(law.elasticForce(0.0), 0.0);
  EXPECT_EQ(law.normalForce(-1e-3, 1.0), 0.0);  // no force out of contact
}

TEST(Contact, ViscousForceFollowsEq3) {
  for (auto form : {DampingForm::Secant, DampingForm::Tangent}) {
    MaterialDef m;
    m.stiffnessNumber = 8400;
    m.viscousDamping = 0.55;
    m.dampingForm = form;
    ContactLaw law(m);
    const double h = 2e-4, hdot = 3e-3, E = std::pow(8400.0, 1.5);
    const double K = form == DampingForm::Secant ? law.elasticForce(h) / h : law.tangentStiffness(h);
    const double expected = law.elasticForce(h) + 0.55 * std::sqrt(2.0 * 1.0 * K) * hdot;
    EXPECT_NEAR(law.normalForce(h, hdot), expected, 1e-12 * E * h);
  }
}

TEST(Contact, TensileForceKeptUnlessClamped) {
  MaterialDef m;
  m.viscousDamping = 0.98;
  ContactLaw law(m);
  EXPECT_LT(law.normalForce(1e-6, -1.0), 0.0);
  m.clampTensile = true;
  ContactLaw clamped(m);
  EXPECT_EQ(clamped.normalForce(1e-6, -1.0), 0.0);
}

// The paper's quoted coefficients (0.87, 0.49, 0.17, 3.3e-3) come out with the secant
// stiffness in Eq. 3 (docs/validation.md, restitution table), to the printed digits, at impact speeds two decades apart.
TEST(Collision, SecantRestitutionMatchesPaperAtAllSpeeds) {
  const double zeta[4] = {0.05, 0.25, 0.55, 0.98};
  const double paper[4] = {0.87, 0.49, 0.17, 3.3e-3};
  const double digit[4] = {0.005, 0.005, 0.005, 0.05e-3};  // half a unit of the last printed digit
  for (int k = 0; k < 4; ++k) {
    double first = 0;
    for (double v : {1e-3, 1e-2, 1e-1}) {
      CollisionDef d;
      d.material.viscousDamping = zeta[k];
      d.impactVelocity = v;
      CollisionResult r = simulateCollision(d);
      EXPECT_TRUE(r.separated);
      EXPECT_NEAR(r.restitution, paper[k], digit[k]) << "zeta " << zeta[k] << " v " << v;
      if (v == 1e-3) first = r.restitution;
      EXPECT_NEAR(r.restitution, first, 1e-6 * std::max(first, 1e-2)) << "speed dependence";
    }
  }
}

TEST(Collision, TangentRestitutionAsPrinted) {
  const double zeta[3] = {0.05, 0.25, 0.55};
  const double expected[3] = {0.84, 0.41, 0.093};
  const double tol[3] = {0.005, 0.005, 0.0005};
  for (int k = 0; k < 3; ++k) {
    CollisionDef d;
    d.material.viscousDamping = zeta[k];
    d.material.dampingForm = DampingForm::Tangent;
    EXPECT_NEAR(simulateCollision(d).restitution, expected[k], tol[k]);
  }
  CollisionDef d;
  d.material.viscousDamping = 0.98;
  d.material.dampingForm = DampingForm::Tangent;
  CollisionResult r = simulateCollision(d);
  EXPECT_FALSE(r.separated);
  EXPECT_LT(r.restitution, 1e-3);
}

// ζ = 0: the collision is elastic; the energy error shrinks with Δt.
TEST(Collision, ElasticEnergyConservedAndConvergesWithTimeStep) {
  double prev = 1;
  for (double delta : {0.04, 0.02, 0.01}) {
    CollisionDef d;
    d.material.viscousDamping = 0;
    d.timeStepFactor = delta;
    CollisionResult r = simulateCollision(d);
    const double err = std::abs(1.0 - r.restitution * r.restitution);
    EXPECT_LT(err, 1e-4) << "delta " << delta;
    EXPECT_LT(err, prev) << "error must shrink with the time step";
    prev = err;
  }
}

TEST(Collision, ElasticMaxDeflectionMatchesHertz) {
  CollisionDef d;
  d.material.viscousDamping = 0;
  d.impactVelocity = 0.01;
  CollisionResult r = simulateCollision(d);
  const double h = hertzMaxDeflection(8400, 0.01);
  EXPECT_NEAR(r.maxDeflection, h, 1e-3 * h);
  // Hertz contact time: 2.9432 h_max / V for the relative motion.
  EXPECT_NEAR(r.contactTime, 2.9432 * h / 0.01, 0.01 * 2.9432 * h / 0.01);
}
