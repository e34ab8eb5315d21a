// The run description (engine/include/beadpack/run_description.h) and its three mappings:
// the run file's /parameters (io/run_file.h), the CLI option groups (app/cli.h) and the
// presets' run tables (app/presets.h). Each test states what could go wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <type_traits>

#include "beadpack/io/run_file.h"
#include "beadpack/reference/paper.h"
#include "beadpack/run_description.h"
#include "cli.h"
#include "presets.h"
#include "run_common.h"

using namespace bp;

namespace {
// Parses `args` (after the program name) into a sub-command declared by `declare`.
void parse(const std::function<void(CLI::App*)>& declare, std::vector<std::string> args) {
  CLI::App app("test");
  CLI::App* sub = app.add_subcommand("cmd");
  declare(sub);
  args.insert(args.begin(), "cmd");
  std::reverse(args.begin(), args.end());
  app.parse(args);
}
}  // namespace

// One default per quantity: the description's engine quantities are the engine definitions'.
TEST(RunDescription, DefaultsAreTheEngineDefinitions) {
  const RunDescription d;
  EXPECT_EQ(d.material.kappa, MaterialDef{}.stiffnessNumber);
  EXPECT_EQ(d.material.zeta, MaterialDef{}.viscousDamping);
  EXPECT_EQ(d.cell.n, AssembleDef{}.n);
  EXPECT_EQ(d.cell.seed, AssembleDef{}.seed);
  EXPECT_EQ(d.cell.phi0, AssembleDef{}.phi0);
  EXPECT_EQ(d.cell.timeStepFactor, SystemDef{}.timeStepFactor);
  EXPECT_EQ(d.cell.cellMassFactor, SystemDef{}.cellMassFactor);
  EXPECT_EQ(d.cell.skin, SystemDef{}.skin);
  EXPECT_EQ(d.control.tauStep, StaticDef{}.tauStep);
  EXPECT_EQ(d.control.forceTolerance, EquilibriumCriteria{}.force);
  EXPECT_EQ(d.control.moveThreshold, QuasistaticDef{}.moveThreshold);
  EXPECT_EQ(defaultStepBudget("O"), AssembleDef{}.maxSteps);
  EXPECT_EQ(defaultStepBudget("S"), StaticDef{}.maxStepsPerIncrement);
  EXPECT_EQ(defaultStepBudget("Q"), QuasistaticDef{}.maxIterations);
  EXPECT_EQ(defaultStepBudget("D"), 0u);
  EXPECT_EQ(d.validate(), "");
}

// The engine definitions made from a description carry every field they take.
TEST(RunDescription, EngineDefinitions) {
  RunDescription d;
  d.material = {12345, 0.3, "tangent", true};
  d.cell = {77, 9, 0.2, 0.03, 0.5, 0.3};
  d.control.pressure = 2;
  d.control.inertia = 0.04;
  d.control.targetStrain = 3;
  d.control.stepBudget = 999;
  d.control.strainStep = 1e-3;
  d.control.forceTolerance = 2e-5;
  d.control.stressTolerance = 3e-5;
  d.control.moveThreshold = 0.2;
  d.output.sampleEvery = 11;
  d.output.snapshotEveryStrain = 0.5;
  d.threads = 2;
  const SystemDef s = systemDef(d);
  EXPECT_EQ(s.material.stiffnessNumber, 12345);
  EXPECT_EQ(s.material.viscousDamping, 0.3);
  EXPECT_EQ(s.material.dampingForm, DampingForm::Tangent);
  EXPECT_TRUE(s.material.clampTensile);
  EXPECT_EQ(s.timeStepFactor, 0.03);
  EXPECT_EQ(s.cellMassFactor, 0.5);
  EXPECT_EQ(s.skin, 0.3);
  EXPECT_EQ(s.threads, 2);
  const AssembleDef a = assembleDef(d);
  EXPECT_EQ(a.n, 77u);
  EXPECT_EQ(a.seed, 9u);
  EXPECT_EQ(a.phi0, 0.2);
  EXPECT_EQ(a.pressure, 2);
  EXPECT_EQ(a.maxSteps, 999u);
  const ShearDef sh = shearDef(d);
  EXPECT_EQ(sh.inertia, 0.04);
  EXPECT_EQ(sh.sigma22, 2);
  EXPECT_EQ(sh.targetStrain, 3);
  EXPECT_EQ(sh.sampleEvery, 11u);
  EXPECT_EQ(sh.snapshotEveryStrain, 0.5);
  const StaticDef st = staticDef(d);
  EXPECT_EQ(st.pressure, 2);
  EXPECT_EQ(st.tauStep, d.control.tauStep);
  EXPECT_EQ(st.maxStepsPerIncrement, 999u);
  RunDescription unset = d;
  unset.control.stepBudget = 0;  // not set: StaticDef's, the paper's 5e7
  EXPECT_EQ(staticDef(unset).maxStepsPerIncrement, StaticDef{}.maxStepsPerIncrement);
  const QuasistaticDef q = quasistaticDef(d);
  EXPECT_EQ(q.strainStep, 1e-3);
  EXPECT_EQ(q.maxIterations, 999u);
  EXPECT_EQ(q.criteria.force, 2e-5);
  EXPECT_EQ(q.criteria.stress, 3e-5);
  EXPECT_EQ(q.moveThreshold, 0.2);
}

// validate() refuses each bad value with one line naming the parameter by its schema key.
TEST(RunDescription, ValidateNamesTheParameter) {
  auto why = [](const std::function<void(RunDescription&)>& f) {
    RunDescription d;
    f(d);
    return d.validate();
  };
  EXPECT_EQ(why([](RunDescription& d) { d.material.kappa = -1; }),
            "parameter kappa = -1 is outside the meaningful range of a stiffness number κ, [1, 1e+08]");
  EXPECT_NE(why([](RunDescription& d) { d.material.zeta = NAN; }).find("parameter zeta = nan"), std::string::npos);
  EXPECT_NE(why([](RunDescription& d) { d.cell.skin = 0; }).find("parameter skin = 0"), std::string::npos);
  EXPECT_NE(why([](RunDescription& d) { d.control.pressure = INFINITY; }).find("parameter pressure"), std::string::npos);
  EXPECT_NE(why([](RunDescription& d) { d.control.targetStrain = -2; }).find("parameter target_strain = -2"), std::string::npos);
  EXPECT_NE(why([](RunDescription& d) { d.material.damping = "linear"; }).find("parameter damping = 'linear'"),
            std::string::npos);
  for (const std::string& w : {why([](RunDescription& d) { d.cell.timeStepFactor = 0; }),
                               why([](RunDescription& d) { d.control.moveThreshold = -1; })})
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
}

// The stored fields have distinct keys (the run file's attributes, the presets' field names).
TEST(RunDescription, StoredKeysAreDistinct) {
  RunDescription d;
  std::set<std::string> keys;
  size_t count = 0, optional = 0;
  forEachStoredField(d, [&](const char* key, auto&, bool sinceQ) {
    keys.insert(key);
    ++count;
    optional += sinceQ;
  });
  EXPECT_EQ(keys.size(), count);
  EXPECT_EQ(count, 25u);
  EXPECT_EQ(optional, 4u);
}

// Every stored field survives a run file round trip, with its own value (a field written
// under another's key, or not read back, would fail here).
TEST(RunDescription, RunFileRoundTrip) {
  io::RunData run;
  RunDescription& d = run.params;
  d.material = {1234.5, 0.25, "tangent", true};
  d.cell = {0, 42, 0.21, 0.033, 0.7, 0.31};
  d.control = {"Q", 1.5, 0.07, 2.5, 0.011, 777, 0.002, 3e-5, 4e-5, 0.05};
  d.output = {13, 0.125, 99};
  d.threads = 3;
  d.source = "pack.h5";
  d.version = "test";
  const std::string path = (std::filesystem::temp_directory_path() / "test_run_description.h5").string();
  io::writeRunFile(path, run);
  const RunDescription back = io::readRunFile(path).params;
  std::filesystem::remove(path);
  size_t compared = 0;
  RunDescription copy = back;
  forEachStoredField(d, [&](const char* key, const auto& v, bool) {
    forEachStoredField(copy, [&](const char* k2, const auto& w, bool) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::decay_t<decltype(w)>>)
        if (std::string(key) == k2) {
          EXPECT_EQ(v, w) << key;
          ++compared;
        }
    });
  });
  EXPECT_EQ(compared, 25u);
  EXPECT_EQ(back.output.checkpointSeconds, RunDescription::Output{}.checkpointSeconds);  // not stored
}

// The CLI groups: a flag fills its field; a value outside the Quantity range is refused at
// parse time; the default shown is the value the field held (a command-level default too).
TEST(RunDescription, CliGroups) {
  RunDescription d;
  parse([&](CLI::App* s) {
          cli::addMaterial(s, d.material, cli::kMaterial | cli::kClampTensile);
          cli::addCell(s, d.cell, cli::kGas | cli::kNumerics);
          cli::addControl(s, d.control, cli::kInertia | cli::kStrain | cli::kSigma22 | cli::kTauStep);
          cli::addOutput(s, d.output, cli::kSampleEvery | cli::kSnapshotEvery | cli::kCheckpointEvery);
        },
        {"--kappa", "39000", "--zeta", "0.5", "--damping", "tangent", "--clamp-tensile", "--n", "500", "--seed", "7",
         "--phi0", "0.2", "--delta", "0.04", "--cell-mass", "0.5", "--skin", "0.3", "--inertia", "0.01", "--strain", "2",
         "--sigma22", "1.5", "--dtau", "0.01", "--sample-every", "10", "--snapshot-every-strain", "0.1",
         "--checkpoint-every", "60"});
  EXPECT_EQ(d.material.kappa, 39000);
  EXPECT_EQ(d.material.zeta, 0.5);
  EXPECT_EQ(d.material.damping, "tangent");
  EXPECT_TRUE(d.material.clampTensile);
  EXPECT_EQ(d.cell.n, 500u);
  EXPECT_EQ(d.cell.seed, 7u);
  EXPECT_EQ(d.cell.phi0, 0.2);
  EXPECT_EQ(d.cell.timeStepFactor, 0.04);
  EXPECT_EQ(d.cell.cellMassFactor, 0.5);
  EXPECT_EQ(d.cell.skin, 0.3);
  EXPECT_EQ(d.control.inertia, 0.01);
  EXPECT_EQ(d.control.targetStrain, 2);
  EXPECT_EQ(d.control.pressure, 1.5);
  EXPECT_EQ(d.control.tauStep, 0.01);
  EXPECT_EQ(d.output.sampleEvery, 10u);
  EXPECT_EQ(d.output.snapshotEveryStrain, 0.1);
  EXPECT_EQ(d.output.checkpointSeconds, 60);

  RunDescription e;
  EXPECT_THROW(parse([&](CLI::App* s) { cli::addMaterial(s, e.material); }, {"--kappa", "1e9"}), CLI::ValidationError);
  EXPECT_THROW(parse([&](CLI::App* s) { cli::addMaterial(s, e.material); }, {"--damping", "linear"}), CLI::ValidationError);
  EXPECT_THROW(parse([&](CLI::App* s) { cli::addCell(s, e.cell, cli::kN); }, {"--n", "1"}), CLI::ValidationError);
  EXPECT_THROW(parse([&](CLI::App* s) { cli::addControl(s, e.control, cli::kInertia); }, {"--inertia", "nan"}),
               CLI::ValidationError);

  // Defaults shown: the struct's, prepare's κ1, and each procedure's step budget.
  CLI::App app("test");
  RunDescription pack = app::packingDescription();
  EXPECT_EQ(pack.material.kappa, reference::kKappa1);
  const cli::MaterialOptions m = cli::addMaterial(&app, pack.material);
  EXPECT_EQ(m.kappa->get_default_str(), "39000");
  EXPECT_EQ(m.zeta->get_default_str(), "0.98");
  RunDescription s;
  CLI::App app2("test");
  EXPECT_EQ(cli::addControl(&app2, s.control, cli::kStepBudget, "S").stepBudget->get_default_str(), "50000000");
  EXPECT_EQ(s.control.stepBudget, StaticDef{}.maxStepsPerIncrement);
  // Inherited numerics show no default (they are the packing's) and say so.
  RunDescription sh;
  CLI::App app3("test");
  const cli::CellOptions c = cli::addCell(&app3, sh.cell, cli::kDelta, /*inherited=*/true);
  EXPECT_EQ(c.delta->get_default_str(), "");
  EXPECT_NE(c.delta->get_description().find("the packing's"), std::string::npos);
}

// A preset's run tables are a file of the description: each key fills its field and is
// listed in runKeys; a key it does not give keeps the struct's default.
TEST(RunDescription, PresetRunTables) {
  const app::Preset p = app::parsePreset(
      "[cell]\nn = 400\n[material]\nkappa = 39000.0\ndamping = \"tangent\"\n[control]\ninertia = 0.02\n"
      "target_strain = 2.0\ntau_step = 0.01\nmax_steps_per_increment = 4000000\n[output]\nsample_every = 5\n",
      "t.toml", "t");
  EXPECT_EQ(p.run.cell.n, 400u);
  EXPECT_EQ(p.run.material.kappa, 39000);
  EXPECT_EQ(p.run.material.damping, "tangent");
  EXPECT_EQ(p.run.control.inertia, 0.02);
  EXPECT_EQ(p.run.control.targetStrain, 2.0);
  EXPECT_EQ(p.run.output.sampleEvery, 5u);
  EXPECT_EQ(p.run.control.tauStep, 0.01);
  EXPECT_EQ(p.run.control.stepBudget, 4000000u);
  EXPECT_EQ(p.runKeys, (std::set<std::string>{"n", "kappa", "damping", "inertia", "target_strain", "sample_every",
                                               "tau_step", "max_steps_per_increment"}));
  EXPECT_FALSE(p.sets("zeta"));
  EXPECT_EQ(p.run.material.zeta, RunDescription::Material{}.zeta);
  auto refused = [](const std::string& text) {
    try {
      app::parsePreset(text, "t.toml", "t");
    } catch (const cli::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused("[material]\nkappa = \"x\"\n").find("[material] kappa must be a number"), std::string::npos);
  EXPECT_NE(refused("[cell]\nphi0 = 0.9\n").find("outside the meaningful range"), std::string::npos);
  EXPECT_NE(refused("[cell]\nn = 2.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(refused("[material]\ntau_step = 0.1\n").find("unknown key 'tau_step' in [material]"), std::string::npos);
  EXPECT_NE(refused("[control]\nprocedure = \"S\"\n").find("unknown key 'procedure'"), std::string::npos);
  EXPECT_NE(refused("[material]\ndamping = \"linear\"\n").find("secant"), std::string::npos);
  // The first format's tables name their successors instead of being read differently.
  EXPECT_NE(refused("[packing]\nn = 400\n").find("[material] kappa, zeta, damping and [cell] n, seed, phi0"), std::string::npos);
  EXPECT_NE(refused("[static]\ndtau = 0.01\n").find("[control] tau_step"), std::string::npos);
}

// Every numeric stored field has a range, in the schema's order, and the description's
// defaults are inside (or 0 where 0 means "not set").
TEST(RunDescription, EveryParameterHasItsRange) {
  std::vector<std::string> stored, ranged;
  const RunDescription d;
  forEachStoredField(d, [&](const char* key, const auto& value, bool) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      stored.push_back(key);
      const ParameterRange* r = parameterRange(key);
      ASSERT_NE(r, nullptr) << key;
      EXPECT_TRUE(inRange(*r, double(value)) || (r->zeroUnset && value == 0)) << key << " = " << double(value);
    }
  });
  size_t n = 0;
  const ParameterRange* all = parameterRanges(&n);
  for (size_t i = 0; i < n; ++i) ranged.push_back(all[i].key);
  EXPECT_EQ(stored, ranged);
  EXPECT_EQ(d.validate(), "");
  EXPECT_EQ(parameterRange("damping"), nullptr);
  EXPECT_EQ(parameterRange("no_such_key"), nullptr);
}

// One validation: for every parameter, a value just inside each bound and one just outside
// are judged alike by checkParameter, by RunDescription::validate, by the CLI flag's
// validator (cli::parameter) and by a preset's run table.
TEST(RunDescription, OneValidationForCliPresetAndRunFile) {
  size_t n = 0;
  const ParameterRange* all = parameterRanges(&n);
  for (size_t i = 0; i < n; ++i) {
    const ParameterRange& r = all[i];
    const double step = r.whole ? 1.0 : 1e-9 * std::max(1.0, std::abs(r.hi));
    std::vector<std::pair<double, bool>> cases = {{r.lowOpen ? r.lo : r.lo - (r.whole ? 1 : std::max(1e-12, r.lo * 1e-6)), false},
                                                  {r.highOpen ? r.hi : (r.whole ? 2 * r.hi : r.hi * (1 + 1e-6)), false},  // 2 hi: hi + 1 may round to hi
                                                  {r.lowOpen ? r.lo + step : r.lo, true},
                                                  {r.highOpen ? r.hi - step : r.hi, true}};
    for (const auto& [v, ok] : cases) {
      if (r.whole && v < 0) continue;  // a whole number below 0 is refused as text ("-1"), not by range
      if (v == 0 && r.zeroUnset) continue;  // "not set" in a run file
      const std::string text = r.whole ? std::to_string((unsigned long long)v) : app::shortestNumber(v);
      EXPECT_EQ(checkParameter(r.key, v).empty(), ok) << r.key << " = " << text;
      // The run file's reader.
      RunDescription d;
      bool assigned = false;
      forEachStoredField(d, [&](const char* key, auto& value, bool) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
          if (std::string(key) == r.key) { value = T(v); assigned = true; }
      });
      ASSERT_TRUE(assigned) << r.key;
      EXPECT_EQ(d.validate().empty(), ok) << r.key << " = " << text << ": " << d.validate();
      // The CLI.
      CLI::Validator cv = cli::parameter(r.key);
      std::string arg = text;
      EXPECT_EQ(cv(arg).empty(), ok) << "--" << r.key << " " << text;
      // A preset (threads belongs to the command, not to a preset table).
      if (std::string(r.group) == "run") continue;
      const std::string toml = "[" + std::string(r.group) + "]\n" + r.key + " = " + text + "\n";
      bool parsed = true;
      try {
        app::parsePreset(toml, "t.toml", "t");
      } catch (const cli::InputError&) {
        parsed = false;
      }
      EXPECT_EQ(parsed, ok) << toml;
    }
  }
}
