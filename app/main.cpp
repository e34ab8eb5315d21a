// beadpack: the command line. Each subcommand registers itself (add* in cli.h);
// main parses, runs the chosen body and maps errors to exit codes:
// 0 success, 2 bad input (one line on stderr), 1 internal failure; a command may return 3
// for "ran but did not reach its goal" (e.g. a packing that did not equilibrate).
#include <iostream>

#include "cli.h"

int main(int argc, char** argv) {
  CLI::App app{
      "beadpack — simulate, measure and render frictionless bead packs\n"
      "(Peyneau & Roux 2008, 'Frictionless bead packs have macroscopic friction, but no dilatancy')",
      "beadpack"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "beadpack 0.1.0");
  bp::cli::CommandBody body;
  bp::app::addCollide(app, body);
  bp::app::addSweep(app, body);
  bp::app::addReport(app, body);
  bp::app::addExportLammps(app, body);
  bp::app::addImportLammps(app, body);
  bp::app::addInfo(app, body);
  bp::app::addPrepare(app, body);
  bp::app::addShear(app, body);
  bp::app::addAnalyze(app, body);
  bp::app::addProfile(app, body);
  bp::app::addStatic(app, body);
  bp::app::addCompare(app, body);
  bp::app::addBench(app, body);
  bp::app::addSlider(app, body);
#ifdef BEADPACK_WITH_RENDER
  bp::app::addRender(app, body);
  bp::app::addDemo(app, body);
#endif

  std::string cmd = "beadpack";
  if (argc == 1) {
    std::cout << app.help();
    return 0;
  }
  // An unknown first word is a mistyped command, not a missing one.
  if (argv[1][0] != '-') {
    bool known = false;
    for (auto* sub : app.get_subcommands([](CLI::App*) { return true; }))
      known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "beadpack: error: unknown command '" << argv[1] << "' (see beadpack --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
    for (auto* sub : app.get_subcommands()) cmd += " " + sub->get_name();
    return body ? body() : 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    for (auto* sub : app.get_subcommands()) cmd += " " + sub->get_name();
    std::string what = e.what();
    for (auto& c : what) if (c == '\n') c = ' ';
    std::cerr << cmd << ": error: " << what << " (see --help)\n";
    return 2;
  } catch (const bp::cli::InputError& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << cmd << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
