// The GUI's simulation side without a window (app/gui/shear_sim.h, beadpack_gui_core): the
// shear lessons run the CLI's procedures on the CLI's parameter set, and check a setting the
// way the CLI checks the flag. Each test states what could go wrong.
#include <gtest/gtest.h>

#include <string>

#include "beadpack/procedures.h"
#include "beadpack/run_description.h"
#include "lesson.h"
#include "presets.h"
#include "shear_sim.h"

using namespace bp;
using namespace bp::gui;

namespace {
// Ticks a run until it has left procedure O (or `maxTicks` ticks).
void runO(ShearRun& r, int maxTicks = 100000) {
  for (int k = 0; k < maxTicks && r.phase == 'O'; ++k) r.tick();
}

bool refused(ShearSettings& s, const std::string& key, const std::string& value) {
  try {
    setShearSetting(s, key, value);
  } catch (const SettingError&) {
    return true;
  }
  return false;
}
}  // namespace

// Procedure O in the lesson is `beadpack prepare`'s: it ends in equilibrium (not at a budget of
// 0, the bug a merge once made: O took the lesson's D budget and ended at once), with the
// same packing bit for bit as the CLI's procedure O on the same description, though the GUI
// advances it in ticks of its speed setting.
TEST(GuiShearRun, ProcedureOEquilibratesAsInPrepare) {
  ShearSettings s;
  ASSERT_TRUE(setShearSetting(s, "n", "60"));
  ASSERT_TRUE(setShearSetting(s, "speed", "317"));  // ticks off the 200-step test grid
  ShearRun r;
  r.reset(s);
  runO(r);
  ASSERT_EQ(r.phase, 'D');
  EXPECT_TRUE(r.oEquilibrated) << r.status();
  EXPECT_EQ(r.status().find("budget ran out"), std::string::npos) << r.status();
  ASSERT_TRUE(r.packed);

  RunDescription d = s.run;  // what `beadpack prepare --n 60` runs (prepare's own O budget)
  d.control.procedure = "O";
  d.control.stepBudget = defaultStepBudget("O");
  System cli = makeGasSystem(systemDef(d), assembleDef(d));
  const AssembleResult o = runProcedureO(cli, assembleDef(d));
  ASSERT_TRUE(o.equilibrated);
  EXPECT_EQ(System(systemDef(s.run), *r.packed).stateHash(), cli.stateHash());
  EXPECT_EQ(r.phiIso, cli.packingFraction());
}

// D after O is procedure D of the settings' description: I, σ22 = P and the target strain.
TEST(GuiShearRun, ProcedureDTakesTheDescription) {
  ShearSettings s;
  setShearSetting(s, "n", "50");
  setShearSetting(s, "inertia", "0.05");
  setShearSetting(s, "strain", "0.01");
  setShearSetting(s, "skip_o", "on");  // the demo path: shear the gas at the first test point
  ShearRun r;
  r.reset(s);
  runO(r);
  ASSERT_EQ(r.phase, 'D');
  ASSERT_TRUE(r.shear);
  EXPECT_EQ(r.shear->def().inertia, 0.05);
  EXPECT_EQ(r.shear->def().sigma22, s.run.control.pressure);
  EXPECT_EQ(r.shear->def().targetStrain, 0.01);
  for (int k = 0; k < 100000 && !r.finished; ++k) r.tick();
  EXPECT_TRUE(r.finished);
  // It stops at the first step that reaches the target (γ̇ = I is imposed: I Δt per step).
  EXPECT_GE(r.sys->shearStrain(), 0.01);
  EXPECT_LT(r.sys->shearStrain(), 0.01 + 0.05 * r.sys->timeStep() * (1 + 1e-9));
}

// One validation: a setting that is a run parameter takes the parameter's range (the CLI's
// flag, the preset key and the run file's reader alike); the GUI narrows only N and the S
// budget, with its own stated limits.
TEST(GuiSettings, RangesAreTheParameters) {
  ShearSettings s;
  struct Case { const char* key; const char* value; bool ok; };
  const Case cases[] = {
      {"kappa", "0.5", false},   {"kappa", "1", true},        {"kappa", "1e8", true},    {"kappa", "2e8", false},
      {"zeta", "-0.1", false},   {"zeta", "10", true},        {"inertia", "1e-6", true}, {"inertia", "1.5", false},
      {"phi0", "0.4", true},     {"phi0", "0.45", false},     {"dtau", "0.999", true},   {"dtau", "1", false},
      {"strain", "1e4", true},   {"strain", "0", false},      {"seed", "2.5", false},    {"threads", "0", false},
      {"kappa", "nan", false},   {"n", "49", false},          {"n", "4000", true},       {"n", "4001", false},
      {"s_budget", "999", false}, {"s_budget", "50000000", true}, {"s_budget", "50000001", false}};
  for (const Case& c : cases) {
    EXPECT_EQ(!refused(s, c.key, c.value), c.ok) << c.key << "=" << c.value;
    const char* parameter = std::string(c.key) == "dtau" ? "tau_step"
                            : std::string(c.key) == "strain" ? "target_strain"
                            : std::string(c.key) == "s_budget" ? "max_steps_per_increment"
                                                                : c.key;
    // Inside the GUI's own limits the verdict is the parameter's.
    if (std::string(c.key) != "n" && std::string(c.key) != "s_budget" && std::string(c.value) != "nan")
      EXPECT_EQ(checkParameter(parameter, std::stod(c.value)).empty(), c.ok) << c.key << "=" << c.value;
  }
  EXPECT_FALSE(setShearSetting(s, "bogus", "1"));
}

// The settings are the run description: every setting lands in its field, and the list the
// settings file stores reads back to the same description.
TEST(GuiSettings, SettingsAreTheRunDescription) {
  ShearSettings s;
  struct Field { const char* key; const char* parameter; const char* text; double value; };
  const Field fields[] = {{"n", "n", "123", 123},           {"kappa", "kappa", "39000", 39000},
                          {"zeta", "zeta", "0.5", 0.5},      {"inertia", "inertia", "0.003", 0.003},
                          {"seed", "seed", "7", 7},          {"phi0", "phi0", "0.2", 0.2},
                          {"strain", "target_strain", "1.5", 1.5}, {"dtau", "tau_step", "0.01", 0.01},
                          {"s_budget", "max_steps_per_increment", "200000", 200000}, {"threads", "threads", "2", 2}};
  for (const Field& f : fields) ASSERT_TRUE(setShearSetting(s, f.key, f.text)) << f.key;
  ASSERT_TRUE(setShearSetting(s, "procedure", "S"));
  for (const Field& f : fields) EXPECT_EQ(parameterValue(s.run, f.parameter), f.value) << f.key;
  EXPECT_EQ(s.run.control.procedure, "S");
  EXPECT_EQ(staticDef(s.run).tauStep, 0.01);
  EXPECT_EQ(staticDef(s.run).maxStepsPerIncrement, 200000u);
  ShearSettings back;
  for (const auto& [k, v] : shearSettingList(s)) ASSERT_TRUE(setShearSetting(back, k, v)) << k << "=" << v;
  size_t n = 0;
  const ParameterRange* all = parameterRanges(&n);
  for (size_t i = 0; i < n; ++i)
    EXPECT_EQ(parameterValue(back.run, all[i].key), parameterValue(s.run, all[i].key)) << all[i].key;
  EXPECT_EQ(back.run.control.procedure, "S");
}

// A preset fills the settings through the same description, within the GUI's limits.
TEST(GuiSettings, PresetFillsTheDescription) {
  ShearSettings s;
  applyShearPreset(s, app::parsePreset("[cell]\nn = 256\n[control]\ntau_step = 0.02\n", "p.toml", "p"));
  EXPECT_EQ(s.run.cell.n, 256u);
  EXPECT_EQ(s.run.control.tauStep, 0.02);
  EXPECT_EQ(s.run.material.kappa, lessonRun().material.kappa);  // not given: unchanged
  EXPECT_THROW(applyShearPreset(s, app::parsePreset("[cell]\nn = 5000\n", "p.toml", "p")), SettingError);
  EXPECT_THROW(applyShearPreset(s, app::parsePreset("[control]\nmax_steps_per_increment = 100\n", "p.toml", "p")),
               SettingError);
}
