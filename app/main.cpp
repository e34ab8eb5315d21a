// beadpack: the command line. Each subcommand registers itself (add* in cli.h);
// main parses, runs the chosen body and maps errors to the exit codes of exit_codes.h
// (docs/exit-codes.md): 0 success, 1 internal failure or failed write, 2 bad input (one line
// on stderr), 3 ran but did not reach its goal, 130 interrupted.
#include <csignal>
#include <iostream>

#include "beadpack/io/output_guard.h"
#include "beadpack/version.h"
#include "cli.h"
#include "exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{
      "beadpack — simulate, measure and render frictionless bead packs\n"
      "(Peyneau & Roux 2008, 'Frictionless bead packs have macroscopic friction, but no dilatancy')",
      "beadpack"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("beadpack ") + bp::kVersion);
  bp::cli::CommandBody body;
  {
    using namespace bp::app;
    for (AddCommand* add : {addCollide, addSweep, addReport, addLammps, addExport, addInfo, addPrepare, addShear,
                            addAnalyze, addProfile, addStatic, addCompare, addBench, addSlider, addQuasistatic})
      add(app, body);
#ifdef BEADPACK_WITH_RENDER
    addRender(app, body);
    addDemo(app, body);
#endif
  }

  // Over `ulimit -f` a write must fail with EFBIG (a one-line error, the old file kept),
  // not kill the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  std::string cmd = "beadpack";
  using namespace bp::cli;
  if (argc == 1) {
    // No command is a usage error (exit 2), with the usage on stderr.
    std::cerr << app.help() << "beadpack: error: a command is required (see beadpack --help)\n";
    return kExitBadInput;
  }
  if (argv[1][0] == '-' && std::string(argv[1]) != "--help" && std::string(argv[1]) != "-h" &&
      std::string(argv[1]) != "--version" && std::string(argv[1]).rfind("--help-all", 0) != 0) {
    std::cerr << "beadpack: error: unknown option '" << argv[1] << "' before the command (see beadpack --help)\n";
    return kExitBadInput;
  }
  // An unknown first word is a mistyped command, not a missing one.
  if (argv[1][0] != '-') {
    bool known = false;
    for (auto* sub : app.get_subcommands([](CLI::App*) { return true; }))
      known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "beadpack: error: unknown command '" << argv[1] << "' (see beadpack --help)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
    for (auto* sub : app.get_subcommands()) cmd += " " + sub->get_name();
    return body ? body() : kExitOk;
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
    return kExitBadInput;
  } catch (const bp::cli::InputError& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const bp::cli::NotReachedError& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return kExitNotReached;
  } catch (const bp::io::OutputError& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return e.before ? kExitBadInput : kExitInternal;
  } catch (const std::invalid_argument& e) {
    std::cerr << cmd << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << cmd << ": error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (auto& c : what) if (c == '\n') c = ' ';
    std::cerr << cmd << ": internal error: " << what << "\n";
    return kExitInternal;
  }
}
