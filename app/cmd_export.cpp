// beadpack export: a run's snapshots for ParaView (VTK series with the force network), OVITO and
// ASE (extended XYZ) and LAMMPS tools (a custom dump that import-lammps reads back exactly).
// The formats are in io/include/beadpack/io/export.h; how to open them in docs/interop.md.
//   beadpack export RUN -o DIR --format vtk|xyz|lammps-dump [--frames A:B:S] [--vtk-encoding raw|ascii]
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include "beadpack/force_network.h"
#include "beadpack/io/export.h"
#include "beadpack/io/output_guard.h"
#include "beadpack/io/run_file.h"
#include "cli.h"
#include "run_common.h"

namespace bp::app {

namespace {
namespace fs = std::filesystem;

struct ExportRunOptions {
  std::string input, output, format, frames = "all", encoding = "raw";
  bool json = false;
};

/// The flags of `beadpack export`, bound to the fields above.
void declareFlags(CLI::App* sub, ExportRunOptions& o) {
  sub->description("Write a run's snapshots for ParaView (vtk), OVITO/ASE (xyz) or LAMMPS tools (lammps-dump)");
  sub->add_option("run", o.input, "run file (.h5) with snapshots (a packing: its final configuration)")->required();
  sub->add_option("-o,--output", o.output, "output folder (created if its parent exists; files in it are replaced)")
      ->required();
  sub->add_option("--format", o.format,
                  "vtk: .vtu per snapshot (beads, force network, cell) + .pvd series; xyz: extended XYZ; "
                  "lammps-dump: LAMMPS custom dump")
      ->required()
      ->check(CLI::IsMember({"vtk", "xyz", "lammps-dump"}));
  sub->add_option("--frames", o.frames, "snapshots: all, last, an index, or a:b:step (b exclusive)")
      ->capture_default_str();
  sub->add_option("--vtk-encoding", o.encoding,
                  "vtk data arrays: raw (appended binary, compact) or ascii (inline text, plain XML)")
      ->check(CLI::IsMember({"raw", "ascii"}))
      ->capture_default_str();
  cli::addJson(sub, o.json, "print what was written (files, per-frame contacts) as JSON on stdout");
}

// Writes one file of the export (into the temporary folder); InputError when it fails.
void writeFile(const fs::path& path, const std::function<void(std::ostream&)>& fill) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) fill(out);
  out.close();
  if (!out) throw cli::InputError("cannot write '" + path.string() + "'");
}

// The output folder, normalised ("dir/" → "dir"), after io::checkOutputFolder's checks (not a
// file, not an input, a parent that accepts a new entry) and under its lock for the whole run.
fs::path outputFolder(const std::string& output, const std::string& input, io::OutputLock& lock) {
  io::checkOutputFolder(output, false, {input});
  fs::path out = fs::path(output).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();
  if (out.empty()) out = ".";
  lock = io::OutputLock(out.string());
  return out;
}

// The snapshots of the run (a packing without snapshots: its checkpoint as one frame).
std::vector<Snapshot> runSnapshots(const io::RunData& run, const std::string& input) {
  if (!run.snapshots.empty()) return run.snapshots;
  if (run.checkpoint) {
    System sys(systemDef(run.params), *run.checkpoint);
    return {takeSnapshot(sys)};
  }
  throw cli::InputError("'" + input + "' holds no snapshot to export");
}

// Moves the finished files from `tmp` to `out`: the whole folder when `out` does not exist,
// else file by file (each rename atomic: a file under its final name is always complete).
void publish(const fs::path& tmp, const fs::path& out) {
  if (!fs::exists(out)) {
    fs::rename(tmp, out);
    return;
  }
  for (const auto& e : fs::directory_iterator(tmp)) fs::rename(e.path(), out / e.path().filename());
  fs::remove(tmp);
}

int runExportRun(const ExportRunOptions& o) {
  io::OutputLock lock;
  const fs::path out = outputFolder(o.output, o.input, lock);
  const io::RunData run = readRunOrFail(o.input);
  const std::vector<Snapshot> snaps = runSnapshots(run, o.input);
  const std::vector<size_t> frames = cli::parseFrames(o.frames, snaps.size());
  for (const Snapshot& s : snaps)
    if (s.positions.empty()) throw cli::InputError("'" + o.input + "' holds an empty configuration");
  const ContactLaw law(materialDef(run.params.material));
  const io::VtkEncoding enc = o.encoding == "ascii" ? io::VtkEncoding::Ascii : io::VtkEncoding::Raw;

  // Everything is written to a hidden sibling folder first, then renamed into place.
  fs::path parent = out.parent_path();
  if (parent.empty()) parent = ".";
  const fs::path tmp = parent / ("." + out.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw cli::InputError("cannot create output folder '" + o.output + "': " + ec.message());
  nlohmann::json jframes = nlohmann::json::array();
  std::vector<std::string> files;
  try {
    const int width = std::max<int>(4, int(std::to_string(snaps.size() - 1).size()));
    auto numbered = [&](const char* stem, size_t k, const char* ext) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s_%0*zu.%s", stem, width, k, ext);
      return std::string(buf);
    };
    std::ofstream stream;  // xyz / lammps-dump: one file, a frame per snapshot
    const std::string single = o.format == "xyz" ? "beads.xyz" : o.format == "lammps-dump" ? "beads.lammpstrj" : "";
    if (!single.empty()) {
      stream.open(tmp / single, std::ios::binary | std::ios::trunc);
      if (!stream) throw cli::InputError("cannot write '" + (tmp / single).string() + "'");
      files.push_back(single);
    }
    std::vector<io::PvdEntry> beadsPvd, forcesPvd, cellPvd;
    cli::Progress progress("export " + o.format, double(frames.size()));
    for (size_t f = 0; f < frames.size(); ++f) {
      const size_t k = frames[f];
      const Snapshot& s = snaps[k];
      const ForceNetwork net = forceNetwork(s, law);
      uint64_t carrying = 0;
      for (int c : net.count) carrying += uint64_t(c);
      nlohmann::json jf{{"index", k}, {"step", s.step}, {"time", s.time}, {"strain", s.strain},
                        {"contacts", carrying / 2}, {"z", double(carrying) / double(s.positions.size())}};
      if (o.format == "vtk") {
        const std::vector<io::ForceSegment> segs = io::forceSegments(s, net);
        const std::string b = numbered("beads", k, "vtu"), fo = numbered("forces", k, "vtu"), c = numbered("cell", k, "vtu");
        writeFile(tmp / b, [&](std::ostream& os) { io::writeVtkBeads(os, s, net, enc); });
        writeFile(tmp / fo, [&](std::ostream& os) { io::writeVtkForces(os, s, net, segs, enc); });
        writeFile(tmp / c, [&](std::ostream& os) { io::writeVtkCell(os, s, enc); });
        beadsPvd.push_back({s.time, s.strain, b});
        forcesPvd.push_back({s.time, s.strain, fo});
        cellPvd.push_back({s.time, s.strain, c});
        files.insert(files.end(), {b, fo, c});
        size_t lines = 0;
        for (const Contact& ct : net.contacts) lines += ct.force > 0;
        jf["force_lines"] = lines;
        jf["segments"] = segs.size();
      } else if (o.format == "xyz") {
        io::writeExtxyzFrame(stream, s, net);
      } else {
        io::writeLammpsDumpFrame(stream, s, net);
      }
      jframes.push_back(jf);
      progress.update(double(f + 1));
    }
    progress.finish();
    if (!single.empty()) {
      stream.close();
      if (!stream) throw cli::InputError("cannot write '" + (tmp / single).string() + "'");
    } else {
      writeFile(tmp / "beads.pvd", [&](std::ostream& os) { io::writePvd(os, beadsPvd); });
      writeFile(tmp / "forces.pvd", [&](std::ostream& os) { io::writePvd(os, forcesPvd); });
      writeFile(tmp / "cell.pvd", [&](std::ostream& os) { io::writePvd(os, cellPvd); });
      files.insert(files.end(), {"beads.pvd", "forces.pvd", "cell.pvd"});
    }
    publish(tmp, out);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  if (o.json) {
    nlohmann::json j{{"folder", out.string()}, {"format", o.format}, {"n", snaps.front().positions.size()},
                     {"frames", jframes}, {"files", files}};
    if (o.format == "vtk") j["encoding"] = o.encoding;
    cli::printJson(j);
  } else {
    std::printf("Wrote %zu snapshots of N = %zu as %s to %s/ (%zu files; opening them: docs/interop.md)\n",
                frames.size(), snaps.front().positions.size(), o.format.c_str(), out.string().c_str(), files.size());
  }
  return 0;
}

}  // namespace

void addExport(CLI::App& app, cli::CommandBody& body) {
  cli::addCommand<ExportRunOptions>(app, body, "export", declareFlags, runExportRun);
}

}  // namespace bp::app
