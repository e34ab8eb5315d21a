// Procedures O and D on small systems: criteria met, σ22 held, resumable bit-identically.
#include <gtest/gtest.h>

#include <cmath>

#include "packing_fixture.h"
#include "beadpack/procedures.h"
#include "beadpack/statistics.h"

using namespace bp;

namespace {
SystemDef smallDef() { return fixture::kappa2Def(); }

System assembled(uint32_t n, uint64_t seed) { return fixture::assembledPacking(n, seed); }

/// Procedure D at inertial number I up to strain γ, the other settings at their defaults.
ShearDef shearDef(double inertia, double targetStrain) {
  ShearDef d;
  d.inertia = inertia;
  d.targetStrain = targetStrain;
  return d;
}
}  // namespace

TEST(ProcedureO, SmallPackingMeetsAllThreeCriteria) {
  const AssembleDef a = fixture::smallAssembleDef(100, 3);
  System sys = makeGasSystem(smallDef(), a);
  AssembleResult r = runProcedureO(sys, a);
  ASSERT_TRUE(r.equilibrated) << "steps " << r.steps;
  EquilibriumStatus st = checkEquilibrium(sys, a.criteria);
  EXPECT_LT(st.maxForce, 1e-4);
  EXPECT_LT(st.stressError, 1e-4);
  EXPECT_LT(st.kineticPerBead, 1e-8);
  Sample s = measure(sys);
  // A random close packing: dense, isostatic-like backbone, no beads with 1-3 contacts.
  EXPECT_GT(s.phi, 0.60);
  EXPECT_LT(s.phi, 0.66);
  EXPECT_GT(s.zBackbone, 5.5);
  EXPECT_LT(s.zBackbone, 6.6);
  // One force-carrying contact cannot be balanced within the force tolerance: p1 = 0 by
  // construction. Beads with 2-3 contacts need collinear/coplanar forces, marginal cases
  // that a small packing may hold one of (the paper's p2 = p3 = 0 is checked statistically
  // on N = 1372 packings in bench/, docs/validation.md).
  EXPECT_EQ(s.pn[1], 0.0);
  EXPECT_LE(s.pn[2] + s.pn[3], 2.0 / 100);
  EXPECT_NEAR(s.stress.xx, 1.0, 1e-4);
  EXPECT_NEAR(s.stress.yy, 1.0, 1e-4);
  EXPECT_NEAR(s.stress.zz, 1.0, 1e-4);
}

TEST(ProcedureO, ReportsNotEquilibratedWhenBudgetTooSmall) {
  AssembleDef a;
  a.n = 100;
  a.maxSteps = 500;
  System sys = makeGasSystem(smallDef(), a);
  AssembleResult r = runProcedureO(sys, a);
  EXPECT_FALSE(r.equilibrated);
  EXPECT_EQ(r.steps, 500u);
}

// The steppable driver (what the GUI runs, a tick at a time) against one call to the end
// (what `beadpack prepare` runs): the same tests on the same grid, the same trajectory.
TEST(ProcedureO, DriverInUnevenChunksFollowsTheOneCallTrajectory) {
  const AssembleDef a = fixture::smallAssembleDef(100, 3);
  System one = makeGasSystem(smallDef(), a);
  std::vector<uint64_t> reported;
  DriverCallbacks cb;
  cb.progress = [&](const System& s) { reported.push_back(s.stepCount()); return true; };
  const AssembleResult r = runProcedureO(one, a, cb);
  ASSERT_TRUE(r.equilibrated);
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(reported.front(), 0u);  // reported before the first step, as the loop it replaced
  for (uint64_t s : reported) EXPECT_EQ(s % a.checkEvery, 0u);

  System chunked = makeGasSystem(smallDef(), a);
  AssembleDriver drv(chunked, a);
  const uint64_t chunks[] = {1, 37, 0, 523, 200, 7, 4096};
  for (size_t k = 0; !drv.done(); ++k) {
    ASSERT_LT(k, 100000u);
    drv.advance(chunks[k % 7]);
  }
  EXPECT_TRUE(drv.equilibrated());
  EXPECT_EQ(drv.steps(), r.steps);
  EXPECT_EQ(drv.steps() % a.checkEvery, 0u);  // equilibrium is only ever found on the grid
  EXPECT_EQ(drv.status().maxForce, r.status.maxForce);
  EXPECT_EQ(chunked.stateHash(), one.stateHash());
  EXPECT_TRUE(drv.advance(1000));  // done: it takes no more steps
  EXPECT_EQ(chunked.stepCount(), one.stepCount());
}

TEST(ProcedureO, DriverStopsAtItsBudgetWithAFinalTest) {
  AssembleDef a;
  a.n = 100;
  a.maxSteps = 500;
  System sys = makeGasSystem(smallDef(), a);
  AssembleDriver drv(sys, a);
  EXPECT_EQ(drv.progress(), 0.0);
  while (!drv.advance(300)) {}
  EXPECT_FALSE(drv.equilibrated());
  EXPECT_EQ(drv.steps(), 500u);  // the budget is not a multiple of checkEvery: tested at 500 too
  EXPECT_EQ(drv.progress(), 1.0);
  EXPECT_GT(drv.status().maxForce, a.criteria.force);
}

TEST(ProcedureD, DriverInUnevenChunksGivesTheSameSamplesSnapshotsAndState) {
  const SystemState s0 = assembled(150, 8).state();
  ShearDef d = shearDef(0.05, 0.05);
  d.snapshotEveryStrain = 0.01;
  std::vector<Sample> samples[2];
  std::vector<uint64_t> snaps[2];
  DriverCallbacks cb[2];
  for (int k = 0; k < 2; ++k) {
    cb[k].sample = [&, k](const Sample& s) { samples[k].push_back(s); };
    cb[k].snapshot = [&, k](const System& s) { snaps[k].push_back(s.stepCount()); };
  }
  System one(smallDef(), s0);
  runProcedureD(one, d, cb[0]);

  System chunked(smallDef(), s0);
  ShearDriver drv(chunked, d);
  EXPECT_EQ(drv.progress(), 0.0);
  const uint64_t chunks[] = {1, 13, 0, 250, 77};
  for (size_t k = 0; !drv.done(); ++k) {
    ASSERT_LT(k, 100000u);
    drv.advance(chunks[k % 5], cb[1]);
  }
  EXPECT_EQ(drv.progress(), 1.0);
  EXPECT_EQ(chunked.stateHash(), one.stateHash());
  EXPECT_GE(chunked.shearStrain(), d.targetStrain);
  ASSERT_EQ(samples[0].size(), samples[1].size());
  ASSERT_GT(samples[0].size(), 10u);
  for (size_t k = 0; k < samples[0].size(); ++k) {
    EXPECT_EQ(samples[0][k].step, samples[1][k].step);
    EXPECT_EQ(samples[0][k].stress.xy, samples[1][k].stress.xy);  // exact
  }
  EXPECT_EQ(snaps[0], snaps[1]);
  EXPECT_GE(snaps[0].size(), 4u);  // γ = 0.01 … 0.04, and 0.05 if the last step reaches it exactly
  EXPECT_LE(snaps[0].size(), 5u);
}

TEST(ProcedureD, ShortRunHoldsSigma22AndShearsMonotonically) {
  System sys = assembled(200, 5);
  const ShearDef d = shearDef(0.05, 2.0);  // long enough for a blocking error bar on σ22 below 0.05 at N = 200
  std::vector<double> s22, strain, mu, L2;
  DriverCallbacks cb;
  cb.sample = [&](const Sample& s) {
    s22.push_back(s.stress.yy);
    strain.push_back(s.strain);
    mu.push_back(s.mu);
    L2.push_back(s.L[1]);
  };
  const Vec3 L0 = sys.cell().L;
  ShearResult r = runProcedureD(sys, d, cb);
  EXPECT_FALSE(r.interrupted);
  EXPECT_GE(sys.shearStrain(), 2.0);
  ASSERT_GT(s22.size(), 100u);
  for (size_t k = 1; k < strain.size(); ++k) EXPECT_GT(strain[k], strain[k - 1]);
  // σ22 = P on average after the transient (a 200-bead sample fluctuates strongly).
  std::vector<double> tail(s22.begin() + s22.size() / 4, s22.end());
  stats::BlockingResult b = stats::blocking(tail);
  EXPECT_NEAR(b.mean, 1.0, 3 * b.error + 0.01) << "error bar " << b.error;
  EXPECT_LT(b.error, 0.05);
  // L1, L3 fixed; L2 moves.
  EXPECT_DOUBLE_EQ(sys.cell().L[0], L0[0]);
  EXPECT_DOUBLE_EQ(sys.cell().L[2], L0[2]);
  EXPECT_NE(sys.cell().L[1], L0[1]);
  // Sane friction: positive, of order 0.1-0.5 at I = 0.05.
  std::vector<double> mt(mu.begin() + mu.size() / 3, mu.end());
  EXPECT_GT(stats::mean(mt), 0.1);
  EXPECT_LT(stats::mean(mt), 0.5);
  // Samples every Δγ = 0.002 by default.
  EXPECT_NEAR(strain[1] - strain[0], 0.002, 2e-4);
}

TEST(ProcedureD, CheckpointAndResumeIsBitIdentical) {
  const SystemState s0 = assembled(150, 8).state();
  const ShearDef d = shearDef(0.05, 0.1);
  std::vector<Sample> full, split;
  DriverCallbacks cbFull;
  cbFull.sample = [&](const Sample& s) { full.push_back(s); };
  System a(smallDef(), s0);
  runProcedureD(a, d, cbFull);

  DriverCallbacks cbSplit;
  cbSplit.sample = [&](const Sample& s) { split.push_back(s); };
  System b(smallDef(), s0);
  ShearDef half = d;
  half.targetStrain = 0.037;
  runProcedureD(b, half, cbSplit);
  System c(smallDef(), b.state());  // "written to disk and read back"
  runProcedureD(c, d, cbSplit);
  EXPECT_EQ(a.stateHash(), c.stateHash());
  ASSERT_EQ(full.size(), split.size());
  for (size_t k = 0; k < full.size(); ++k) {
    EXPECT_EQ(full[k].step, split[k].step);
    EXPECT_EQ(full[k].stress.xy, split[k].stress.xy);  // exact
  }
}

TEST(ProcedureD, StepEstimateFollowsInverseInertiaScaling) {
  EXPECT_EQ(estimateShearSteps(1e-3, 0.01, 1.0), 100000u);
  EXPECT_EQ(estimateShearSteps(1e-3, 0.001, 1.0), 1000000u);
}

// Procedure S on a small packing: τ raised by δτ, every increment equilibrated with all the
// criteria, a τ_max reached; Φ(τ) flat (no dilatancy) up to the first flow, and a sample that
// flowed into a denser, ordered state (Appendix C) flagged as crystallised.
TEST(ProcedureS, RaisesTauEquilibratesEachIncrementAndStops) {
  System sys = assembled(100, 3);
  StaticDef d;
  d.tauStep = 0.03;
  d.maxStepsPerIncrement = 300000;
  StaticRunResult r = runProcedureS(sys, d);
  ASSERT_GE(r.increments.size(), 2u);
  ASSERT_EQ(r.log.size(), r.increments.size() + 1);  // the equilibrated ones and the failure
  EXPECT_FALSE(r.interrupted);
  EXPECT_DOUBLE_EQ(r.tauMax, r.increments.back().tau);
  EXPECT_GT(r.tauMax, 0.0);
  EXPECT_LT(r.tauMax, 1.0);
  EXPECT_LE(r.summary.muFirstFlow, r.tauMax);
  EXPECT_LE(r.summary.muStat, r.tauMax);
  for (size_t k = 0; k < r.increments.size(); ++k) {
    const auto& inc = r.increments[k];
    EXPECT_NEAR(inc.tau, 0.03 * k, 1e-12);
    EXPECT_LT(inc.state.maxNetForce, 1e-4);
    EXPECT_NEAR(inc.state.stress.xx, 1.0, 1e-4);
    EXPECT_NEAR(inc.state.stress.yy, 1.0, 1e-4);
    EXPECT_NEAR(inc.state.stress.zz, 1.0, 1e-4);
    EXPECT_NEAR(-inc.state.stress.xy, inc.tau, 1e-4);
    EXPECT_LT(inc.state.kineticEnergy / 100, 1e-8);
    EXPECT_TRUE(r.log[k].equilibrated);
    EXPECT_EQ(r.log[k].steps, inc.steps);
    if (inc.tau <= r.summary.muFirstFlow + 1e-12) {
      EXPECT_NEAR(inc.state.phi, r.increments.front().state.phi, 0.01 * r.increments.front().state.phi);
    }
    // A random packing of frictionless beads has Φ ≤ Φ_RCP ≈ 0.64; well above it the sample
    // has ordered, and the bond-order detector must say so.
    if (inc.state.phi > 0.665) {
      EXPECT_TRUE(r.log[k].crystallised) << "tau " << inc.tau << " phi " << inc.state.phi;
    }
  }
  EXPECT_FALSE(r.lastStatus.ok);  // the next τ did not equilibrate
  EXPECT_FALSE(r.log.back().equilibrated);
}

// The driver gives the same trajectory whatever the length of its advance() calls, and a
// run rebuilt from System::state() + StaticDriver::state() mid-increment continues
// bit-identically (what `beadpack static --resume` relies on).
TEST(ProcedureS, DriverIsChunkIndependentAndResumesBitIdentically) {
  System base = assembled(80, 5);
  const SystemState packed = base.state();
  StaticDef d;
  d.tauStep = 0.1;
  d.maxStepsPerIncrement = 200000;
  auto finish = [&](System& sys, StaticDriver& drv, uint64_t chunk) {
    while (drv.advance(chunk) != StaticDriver::Event::Finished) {}
    return sys.stateHash();
  };
  System a(base.def(), packed);
  StaticDriver da(a, d);
  const uint64_t hashA = finish(a, da, 1000000000ull);
  ASSERT_GE(da.state().log.size(), 2u);

  System b(base.def(), packed);
  StaticDriver db(b, d);
  // Stop mid-way through the second increment, save, rebuild, continue.
  while (db.state().log.size() < 1) db.advance(700);
  db.advance(700);
  ASSERT_TRUE(db.state().incrementOpen);
  const SystemState saved = b.state();
  const StaticDriverState savedDrv = db.state();
  System c(base.def(), saved);
  StaticDriver dc(c, d, savedDrv);
  const uint64_t hashC = finish(c, dc, 333);
  EXPECT_EQ(hashA, hashC);
  ASSERT_EQ(da.state().log.size(), dc.state().log.size());
  for (size_t k = 0; k < da.state().log.size(); ++k) {
    EXPECT_EQ(da.state().log[k].steps, dc.state().log[k].steps) << k;
    EXPECT_EQ(da.state().log[k].equilibrated, dc.state().log[k].equilibrated) << k;
  }
  EXPECT_FALSE(da.state().log.back().equilibrated);  // the run ends at a failing increment
  EXPECT_EQ(da.state().log.back().steps, d.maxStepsPerIncrement);
  EXPECT_DOUBLE_EQ(da.summary().tauMax, da.state().log[da.state().log.size() - 2].tau);
}

// The opt-in strain cap ends a flowing increment at once; without it the increment runs on.
TEST(ProcedureS, OptInStrainCapEndsAFlowingIncrement) {
  System sys = assembled(80, 6);
  StaticDef d;
  d.tauStep = 0.6;  // far above μ_stat: the second increment flows
  d.maxStepsPerIncrement = 400000;
  d.maxStrainPerIncrement = 0.2;
  StaticDriver drv(sys, d);
  while (drv.advance(5000) != StaticDriver::Event::Finished) {}
  const auto& log = drv.state().log;
  ASSERT_EQ(log.size(), 2u);
  EXPECT_TRUE(log[0].equilibrated);
  EXPECT_FALSE(log[1].equilibrated);
  EXPECT_LT(log[1].steps, d.maxStepsPerIncrement);
  EXPECT_NE(log[1].failure.find("cap"), std::string::npos) << log[1].failure;
  EXPECT_GT(std::abs(log[1].strainEnd - log[1].strainStart), 0.2);
}

// μ_stat, μ_first_flow and the crystallised case from an increment log.
TEST(ProcedureS, SummaryDistinguishesFirstFlowReJammingAndCrystal) {
  auto rec = [](double tau, bool eq, bool flowed, bool crystal) {
    StaticIncrementRecord r;
    r.tau = tau; r.equilibrated = eq; r.flowed = flowed; r.crystallised = crystal;
    return r;
  };
  // Flowed and re-jammed at 0.15, held to 0.2, failed at 0.25.
  StaticSummary s = summarizeStatic({rec(0, 1, 0, 0), rec(0.1, 1, 0, 0), rec(0.15, 1, 1, 0), rec(0.2, 1, 0, 0),
                                     rec(0.25, 0, 1, 0)});
  EXPECT_DOUBLE_EQ(s.tauMax, 0.2);
  EXPECT_DOUBLE_EQ(s.muStat, 0.2);
  EXPECT_DOUBLE_EQ(s.muFirstFlow, 0.1);
  EXPECT_FALSE(s.crystallised);
  EXPECT_EQ(s.equilibrated, 4u);
  // Crystallised during the flow at 0.15: μ_stat of the random packing is 0.1, the crystal's 0.3.
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.1, 1, 0, 0), rec(0.15, 1, 1, 1), rec(0.3, 1, 0, 1), rec(0.35, 0, 0, 1)});
  EXPECT_TRUE(s.crystallised);
  EXPECT_DOUBLE_EQ(s.muStat, 0.1);
  EXPECT_DOUBLE_EQ(s.muStatCrystal, 0.3);
  EXPECT_DOUBLE_EQ(s.muFirstFlow, 0.1);
  // Crystallised only in the failing flow (N = 500, κ1, seed 1 of docs/validation.md): flagged,
  // but no crystal held any τ.
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.19, 1, 0, 0), rec(0.195, 0, 1, 1)});
  EXPECT_TRUE(s.crystallised);
  EXPECT_DOUBLE_EQ(s.muStat, 0.19);
  EXPECT_DOUBLE_EQ(s.muStatCrystal, 0.0);
  // μ over P.
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.2, 1, 0, 0), rec(0.4, 0, 1, 0)}, 2.0);
  EXPECT_DOUBLE_EQ(s.tauMax, 0.2);
  EXPECT_DOUBLE_EQ(s.muStat, 0.1);
  EXPECT_DOUBLE_EQ(s.muFirstFlow, 0.1);
  // No flow at all: all three agree.
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.05, 1, 0, 0), rec(0.1, 0, 0, 0)});
  EXPECT_DOUBLE_EQ(s.muStat, 0.05);
  EXPECT_DOUBLE_EQ(s.muFirstFlow, 0.05);
  // Stopped at the crystal (opt-in): μ_stat as before, the crystal's τ_max not measured.
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.1, 1, 0, 0), rec(0.15, 1, 1, 1)}, 1.0, true);
  EXPECT_TRUE(s.stoppedAtCrystal);
  EXPECT_DOUBLE_EQ(s.muStat, 0.1);
  EXPECT_DOUBLE_EQ(s.muStatCrystal, 0.0);
  s = summarizeStatic({rec(0, 1, 0, 0), rec(0.1, 1, 0, 0), rec(0.15, 0, 1, 0)}, 1.0, true);
  EXPECT_FALSE(s.stoppedAtCrystal);  // failed before any crystal: the rule never fired
}

// The opt-in stop at a crystal ends the run at the first increment that equilibrates
// crystallised; without it the run goes on raising τ.
TEST(ProcedureS, OptInStopAtCrystalEndsTheRunAtTheFirstCrystal) {
  StaticDef d;
  d.tauStep = 0.05;
  d.maxStepsPerIncrement = 200000;
  d.crystalThreshold = 0.001;  // every packing counts as a crystal (random ones hold ≈ 12 % hcp-like beads)
  d.maxTau = 0.05;             // without the rule: τ = 0 and 0.05 (both held at N = 80), then the τ limit
  for (bool stop : {true, false}) {
    System sys = assembled(80, 6);
    d.stopAtCrystal = stop;
    StaticDriver drv(sys, d);
    while (drv.advance(5000) != StaticDriver::Event::Finished) {}
    const auto& log = drv.state().log;
    ASSERT_FALSE(log.empty());
    EXPECT_TRUE(log[0].equilibrated && log[0].crystallised);
    if (stop) {
      EXPECT_EQ(log.size(), 1u);
      EXPECT_TRUE(drv.summary().stoppedAtCrystal);
      EXPECT_DOUBLE_EQ(drv.summary().muStatCrystal, 0.0);
    } else {
      EXPECT_EQ(log.size(), 2u);
      EXPECT_FALSE(drv.summary().stoppedAtCrystal);
      EXPECT_DOUBLE_EQ(drv.summary().muStatCrystal, 0.05);
    }
  }
}
