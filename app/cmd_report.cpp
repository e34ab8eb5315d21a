// beadpack report: rebuilds a sweep folder's report (DIR/report.md, report.json and the
// figures) from its finished runs, e.g. after more points were added or with another
// --discard. The report itself is sweep_report.cpp and sweep_figures.cpp (app/sweep.h).
#include <cstdio>
#include <filesystem>

#include "beadpack/io/output_guard.h"
#include "cli.h"
#include "sweep.h"

namespace bp::app {

namespace {
namespace fs = std::filesystem;
using sweep::Folder;

struct ReportOptions {
  std::string dir;
  double discard = 1.0;
  bool json = false;
};

/// The flags of `beadpack report`, bound to the fields above.
void declareFlags(CLI::App* sub, ReportOptions& o) {
  sub->description("Rebuild DIR/report.md and its figures from a sweep's finished runs");
  cli::addJson(sub, o.json, "print the results (points, fits; also DIR/report.json) as JSON on stdout");
  sub->add_option("dir", o.dir, "sweep folder (from beadpack sweep)")->required();
  sub->add_option("--discard", o.discard, "strain left out of every average, at least (the start-up transient)")
      ->check(cli::physical(cli::Quantity::StrainStep))->capture_default_str();
}

int runReport(const ReportOptions& o) {
  const Folder F{fs::path(o.dir)};
  if (!fs::is_directory(F.dir)) throw cli::InputError("'" + o.dir + "' is not a folder");
  for (const fs::path& f : {F.dir / "report.md", F.dir / "report.json"}) io::checkOutputFile(f.string());
  const nlohmann::json j = sweep::writeReport(F, cli::commandLine(), o.discard);
  std::fprintf(o.json ? stderr : stdout, "wrote %s\n", (F.dir / "report.md").string().c_str());
  if (o.json) cli::printJson(j);
  return 0;
}
}  // namespace

void addReport(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<ReportOptions>(app, body, "report", declareFlags, runReport);
}

}  // namespace bp::app
