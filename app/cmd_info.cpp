// beadpack info: what a run file holds (procedure, parameters, series, snapshots,
// checkpoint, results), as text or as JSON.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "beadpack/io/run_file.h"
#include "cli.h"

namespace bp::app {

namespace {
struct InfoOptions {
  std::string file;
  bool json = false;
};

/// The flags of `beadpack info`, bound to the fields above.
void declareFlags(CLI::App* sub, InfoOptions& o) {
  sub->description("Show what a run file holds: procedure, parameters, series, checkpoint");
  // No CLI::ExistingFile check: the io layer gives the one-line reason (missing,
  // not HDF5, truncated, not a beadpack run file, other schema version).
  sub->add_option("FILE", o.file, "a beadpack run file (.h5)")->required();
  cli::addJson(sub, o.json, "print a JSON object on stdout");
}

nlohmann::json range(const double r[2]) {
  return nlohmann::json::array({r[0], r[1]});
}

int runInfo(const InfoOptions& o) {
  if (!o.json) {
    std::string text;
    try {
      text = io::describeRunFile(o.file);
    } catch (const io::FileError& e) {
      throw cli::InputError(e.what());
    }
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  io::RunSummary s;
  try {
    s = io::summarizeRunFile(o.file);
  } catch (const io::FileError& e) {
    throw cli::InputError(e.what());
  }
  // The strain covered by the run: series, snapshots and checkpoint together.
  nlohmann::json strain = nullptr;
  bool any = false;
  double lo = 0, hi = 0;
  auto widen = [&](double a, double b) {
    lo = any ? std::min(lo, a) : a;
    hi = any ? std::max(hi, b) : b;
    any = true;
  };
  if (s.seriesRows) widen(s.seriesStrain[0], s.seriesStrain[1]);
  if (s.snapshots) widen(s.snapshotStrain[0], s.snapshotStrain[1]);
  if (s.hasCheckpoint) widen(s.checkpointStrain, s.checkpointStrain);
  if (any) strain = {lo, hi};
  nlohmann::json results = nullptr;
  if (!s.resultsJson.empty()) {
    results = nlohmann::json::parse(s.resultsJson, nullptr, false);
    if (results.is_discarded()) results = nullptr;
  }
  const RunDescription& p = s.params;
  nlohmann::json j = {{"file", o.file},
                      {"schema_version", s.schemaVersion},
                      {"beadpack_version", s.beadpackVersion},
                      {"procedure", p.control.procedure},
                      {"n", p.cell.n},
                      {"kappa", p.material.kappa},
                      {"zeta", p.material.zeta},
                      {"damping", p.material.damping},
                      {"inertia", p.control.inertia},
                      {"pressure", p.control.pressure},
                      {"series_rows", s.seriesRows},
                      {"snapshots", s.snapshots},
                      {"increments", s.increments},
                      {"checkpoint", s.hasCheckpoint},
                      {"strain_range", strain},
                      {"results", results}};
  if (s.seriesRows) j["series_strain_range"] = range(s.seriesStrain);
  if (s.snapshots) j["snapshot_strain_range"] = range(s.snapshotStrain);
  if (s.increments) j["tau_range"] = range(s.incrementTau);
  if (s.hasCheckpoint) {
    j["checkpoint_step"] = s.checkpointStep;
    j["checkpoint_strain"] = s.checkpointStrain;
    j["checkpoint_time"] = s.checkpointTime;
  }
  if (!p.source.empty()) j["source"] = p.source;
  cli::printJson(j);
  return 0;
}
}  // namespace

void addInfo(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<InfoOptions>(app, body, "info", declareFlags, runInfo);
}

}  // namespace bp::app
