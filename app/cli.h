// Shared helpers for the beadpack command line: error convention, validators,
// JSON output and the progress bar. Every subcommand registers itself in main.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace bp::cli {

/// Bad input from the user (flag value, file, config). main() prints one line
/// "beadpack <cmd>: error: <what>" and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Validators for numeric flags: reject nan/inf/overflow (1e400) with a named message.
CLI::Validator finite();
/// Finite and > 0.
CLI::Validator positive();
/// Finite and >= 0.
CLI::Validator nonNegative();
/// Finite and in [lo, hi].
CLI::Validator inRange(double lo, double hi);

/// Print a JSON document on stdout (2-space indent, newline).
void printJson(const nlohmann::json& j);

/// True when stderr is a terminal (progress bars only then).
bool stderrIsTty();

/// A progress bar with ETA on stderr, drawn only on a TTY and at most 10 times a second.
class Progress {
 public:
  /// total: the amount of work (any unit); label: what is being done.
  Progress(std::string label, double total);
  ~Progress();
  /// Report the amount done so far (same unit as total); extra text is appended.
  void update(double done, const std::string& extra = "");
  /// Clear the line.
  void finish();

 private:
  std::string label_;
  double total_;
  bool tty_;
  bool active_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Format seconds as "1h02m", "3m05s" or "12.3s".
std::string formatDuration(double seconds);

/// The signature of a subcommand's body, run after a successful parse.
using CommandBody = std::function<int()>;

}  // namespace bp::cli

// Each subcommand adds itself to the app; the body is stored and run by main().
namespace bp::app {
void addCollide(CLI::App& app, bp::cli::CommandBody& body);
void addSweep(CLI::App& app, bp::cli::CommandBody& body);
void addReport(CLI::App& app, bp::cli::CommandBody& body);
void addExportLammps(CLI::App& app, bp::cli::CommandBody& body);
void addImportLammps(CLI::App& app, bp::cli::CommandBody& body);
void addInfo(CLI::App& app, bp::cli::CommandBody& body);
void addPrepare(CLI::App& app, bp::cli::CommandBody& body);
void addShear(CLI::App& app, bp::cli::CommandBody& body);
void addAnalyze(CLI::App& app, bp::cli::CommandBody& body);
void addProfile(CLI::App& app, bp::cli::CommandBody& body);
void addStatic(CLI::App& app, bp::cli::CommandBody& body);
void addCompare(CLI::App& app, bp::cli::CommandBody& body);
void addBench(CLI::App& app, bp::cli::CommandBody& body);
void addSlider(CLI::App& app, bp::cli::CommandBody& body);
void addRender(CLI::App& app, bp::cli::CommandBody& body);
void addDemo(CLI::App& app, bp::cli::CommandBody& body);
}  // namespace bp::app
