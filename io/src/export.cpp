// Writers of io/export.h: VTK XML (a few dozen lines of XML, written here rather than pulling
// in VTK), extended XYZ and LAMMPS custom dumps.
#include "beadpack/io/export.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "beadpack/io/lammps.h"

namespace bp::io {

std::vector<ForceSegment> forceSegments(const Snapshot& snap, const ForceNetwork& net) {
  std::vector<ForceSegment> out;
  for (size_t k = 0; k < net.contacts.size(); ++k) {
    const Contact& c = net.contacts[k];
    if (!(c.force > 0)) continue;
    for (auto& [a, b] : splitPeriodicSegment(snap.cell, snap.positions[c.i], c.branch)) out.push_back({a, b, k});
  }
  return out;
}

namespace {

// ---------------------------------------------------------------- VTK XML

// One DataArray: its values as bytes (raw encoding) or text (ascii encoding).
struct Array {
  std::string name, type;
  int components = 1;
  size_t tuples = 0;
  std::vector<char> bytes;
  std::string text;
};

template <class T>
const char* vtkType() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, int32_t>) return "Int32";
  else if constexpr (std::is_same_v<T, int64_t>) return "Int64";
  else {
    static_assert(std::is_same_v<T, uint8_t>);
    return "UInt8";
  }
}

template <class T>
Array makeArray(std::string name, int components, const std::vector<T>& v, VtkEncoding enc) {
  Array a;
  a.name = std::move(name);
  a.type = vtkType<T>();
  a.components = components;
  a.tuples = v.size() / size_t(components);
  if (enc == VtkEncoding::Raw) {
    a.bytes.resize(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
    return a;
  }
  for (size_t k = 0; k < v.size(); ++k) {
    if (k) a.text += ' ';
    if constexpr (std::is_same_v<T, double>) a.text += exactNumber(v[k]);
    else a.text += std::to_string(int64_t(v[k]));
  }
  return a;
}

Array vec3Array(std::string name, const std::vector<Vec3>& v, VtkEncoding enc) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const Vec3& x : v) flat.insert(flat.end(), {x[0], x[1], x[2]});
  return makeArray(std::move(name), 3, flat, enc);
}

template <class T>
Array scalar(std::string name, T value, VtkEncoding enc) {
  return makeArray(std::move(name), 1, std::vector<T>{value}, enc);
}

// An unstructured grid: points, cells, and data on the whole set, the points and the cells.
struct Grid {
  std::vector<Array> field, pointData, cellData;
  std::vector<Vec3> points;
  std::vector<int64_t> connectivity, offsets;
  std::vector<uint8_t> types;
};

// Writes the grid; in raw encoding each array (UInt64 byte count + values) goes to the appended
// block, its offset counted from the byte after '_'.
class GridWriter {
 public:
  GridWriter(std::ostream& out, VtkEncoding enc) : out_(out), enc_(enc) {}

  void write(const Grid& g) {
    out_ << "<?xml version=\"1.0\"?>\n<!-- written by beadpack export (docs/interop.md) -->\n"
         << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
         << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
         << "\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
    section("FieldData", "", g.field, true);
    out_ << "<Piece NumberOfPoints=\"" << g.points.size() << "\" NumberOfCells=\"" << g.types.size() << "\">\n";
    section("PointData", "", g.pointData, false);
    section("CellData", "", g.cellData, false);
    section("Points", "", {vec3Array("Points", g.points, enc_)}, false);
    section("Cells", "",
            {makeArray("connectivity", 1, g.connectivity, enc_), makeArray("offsets", 1, g.offsets, enc_),
             makeArray("types", 1, g.types, enc_)},
            false);
    out_ << "</Piece>\n</UnstructuredGrid>\n";
    if (enc_ == VtkEncoding::Raw) {
      out_ << "<AppendedData encoding=\"raw\">\n_";
      out_.write(appended_.data(), std::streamsize(appended_.size()));
      out_ << "\n</AppendedData>\n";
    }
    out_ << "</VTKFile>\n";
  }

 private:
  void section(const char* tag, const char* attrs, const std::vector<Array>& arrays, bool field) {
    if (arrays.empty()) return;
    out_ << "<" << tag << attrs << ">\n";
    for (const Array& a : arrays) {
      out_ << "  <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
           << "\"";
      if (field) out_ << " NumberOfTuples=\"" << a.tuples << "\"";
      if (enc_ == VtkEncoding::Raw) {
        out_ << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
        const uint64_t size = a.bytes.size();
        appended_.append(reinterpret_cast<const char*>(&size), sizeof size);
        appended_.append(a.bytes.data(), a.bytes.size());
      } else {
        out_ << " format=\"ascii\">" << a.text << "</DataArray>\n";
      }
    }
    out_ << "</" << tag << ">\n";
  }

  std::ostream& out_;
  VtkEncoding enc_;
  std::string appended_;  // raw encoding: the <AppendedData> block after '_'
};

void writeGrid(std::ostream& out, const Grid& g, VtkEncoding enc) { GridWriter(out, enc).write(g); }

std::vector<Array> commonField(const Snapshot& s, VtkEncoding enc) {
  std::vector<Array> f;
  f.push_back(scalar("TimeValue", s.time, enc));
  f.push_back(scalar("strain", s.strain, enc));
  f.push_back(scalar("step", int64_t(s.step), enc));
  f.push_back(scalar("lees_edwards_offset", s.cell.offset, enc));
  f.push_back(scalar("shear_rate", s.cell.shearRate(), enc));
  f.push_back(vec3Array("cell_edges", {s.cell.L}, enc));
  return f;
}

}  // namespace

void writeVtkBeads(std::ostream& out, const Snapshot& snap, const ForceNetwork& net, VtkEncoding enc) {
  const size_t n = snap.positions.size();
  const bool haveV = snap.velocities.size() == n;
  Grid g;
  g.field = commonField(snap, enc);
  g.points = snap.positions;
  std::vector<int32_t> id(n), contacts(n);
  std::vector<uint8_t> rattler(n);
  std::vector<double> radius(n, 0.5), meanF(n);
  std::vector<Vec3> v(n, Vec3{0, 0, 0}), w(n);  // written only when the snapshot has velocities
  for (size_t i = 0; i < n; ++i) {
    id[i] = int32_t(i);
    contacts[i] = net.count[i];
    rattler[i] = net.count[i] == 0;
    meanF[i] = net.beadForce[i];
    if (haveV) v[i] = snap.velocities[i];
    w[i] = nonAffineVelocity(snap.cell, snap.positions[i], v[i]);
    g.connectivity.push_back(int64_t(i));
    g.offsets.push_back(int64_t(i + 1));
    g.types.push_back(1);  // VTK_VERTEX
  }
  g.pointData.push_back(makeArray("id", 1, id, enc));
  g.pointData.push_back(makeArray("radius", 1, radius, enc));
  if (haveV) {
    g.pointData.push_back(vec3Array("velocity", v, enc));
    g.pointData.push_back(vec3Array("nonaffine_velocity", w, enc));
  }
  g.pointData.push_back(makeArray("contacts", 1, contacts, enc));
  g.pointData.push_back(makeArray("rattler", 1, rattler, enc));
  g.pointData.push_back(makeArray("mean_f", 1, meanF, enc));
  writeGrid(out, g, enc);
}

void writeVtkForces(std::ostream& out, const Snapshot& snap, const ForceNetwork& net,
                    const std::vector<ForceSegment>& segments, VtkEncoding enc) {
  Grid g;
  g.field = commonField(snap, enc);
  g.field.push_back(scalar("mean_force", net.meanForce, enc));
  int64_t repulsive = 0;
  for (const Contact& c : net.contacts) repulsive += c.force > 0;
  g.field.push_back(scalar("contacts", repulsive, enc));
  std::vector<double> F, f;
  std::vector<int32_t> bi, bj;
  for (const ForceSegment& s : segments) {
    const Contact& c = net.contacts[s.contact];
    g.points.push_back(s.a);
    g.points.push_back(s.b);
    g.connectivity.push_back(int64_t(g.points.size() - 2));
    g.connectivity.push_back(int64_t(g.points.size() - 1));
    g.offsets.push_back(int64_t(g.points.size()));
    g.types.push_back(3);  // VTK_LINE
    F.push_back(c.force);
    f.push_back(net.meanForce > 0 ? c.force / net.meanForce : 0.0);
    bi.push_back(int32_t(c.i));
    bj.push_back(int32_t(c.j));
  }
  g.cellData.push_back(makeArray("F_N", 1, F, enc));
  g.cellData.push_back(makeArray("f", 1, f, enc));
  g.cellData.push_back(makeArray("bead_i", 1, bi, enc));
  g.cellData.push_back(makeArray("bead_j", 1, bj, enc));
  writeGrid(out, g, enc);
}

void writeVtkCell(std::ostream& out, const Snapshot& snap, VtkEncoding enc) {
  Grid g;
  g.field = commonField(snap, enc);
  const Vec3& L = snap.cell.L;
  // VTK_HEXAHEDRON: the x3 = 0 face counter-clockwise, then the x3 = L3 face.
  for (double z : {0.0, L[2]})
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {L[0], 0.0}, {L[0], L[1]}, {0.0, L[1]}})
      g.points.push_back({x, y, z});
  for (int64_t k = 0; k < 8; ++k) g.connectivity.push_back(k);
  g.offsets = {8};
  g.types = {12};
  writeGrid(out, g, enc);
}

void writePvd(std::ostream& out, const std::vector<PvdEntry>& entries) {
  out << "<?xml version=\"1.0\"?>\n<!-- written by beadpack export (docs/interop.md): timestep = time t "
         "[sqrt(m/(aP))]; each file's field data holds the strain -->\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
  for (const PvdEntry& e : entries)
    out << "  <DataSet timestep=\"" << exactNumber(e.time) << "\" part=\"0\" file=\"" << e.file
        << "\"/>  <!-- strain " << exactNumber(e.strain) << " -->\n";
  out << "</Collection>\n</VTKFile>\n";
}

// ---------------------------------------------------------------- XYZ, LAMMPS dump

void writeExtxyzFrame(std::ostream& out, const Snapshot& snap, const ForceNetwork& net) {
  const size_t n = snap.positions.size();
  const bool haveV = snap.velocities.size() == n;
  const PeriodicCell& c = snap.cell;
  auto x = [](double v) { return exactNumber(v); };
  out << n << "\n"
      << "Lattice=\"" << x(c.L[0]) << " 0 0 " << x(c.offset) << " " << x(c.L[1]) << " 0 0 0 " << x(c.L[2])
      << "\" Origin=\"0 0 0\" pbc=\"T T T\" "
      << "Properties=species:S:1:pos:R:3:radius:R:1" << (haveV ? ":velo:R:3:nonaffine_velo:R:3" : "")
      << ":contacts:I:1:rattler:I:1"
      << " Time=" << x(snap.time) << " Strain=" << x(snap.strain) << " Step=" << snap.step
      << " lees_edwards_offset=" << x(c.offset) << " shear_rate=" << x(c.shearRate()) << "\n";
  for (size_t i = 0; i < n; ++i) {
    const Vec3& r = snap.positions[i];
    out << "X " << x(r[0]) << " " << x(r[1]) << " " << x(r[2]) << " 0.5 ";
    if (haveV) {
      const Vec3& v = snap.velocities[i];
      const Vec3 w = nonAffineVelocity(c, r, v);
      out << x(v[0]) << " " << x(v[1]) << " " << x(v[2]) << " " << x(w[0]) << " " << x(w[1]) << " " << x(w[2]) << " ";
    }
    out << net.count[i] << " " << (net.count[i] == 0 ? 1 : 0) << "\n";
  }
}

void writeLammpsDumpFrame(std::ostream& out, const Snapshot& snap, const ForceNetwork& net) {
  const size_t n = snap.positions.size();
  const bool haveV = snap.velocities.size() == n;
  const PeriodicCell& c = snap.cell;
  auto x = [](double v) { return exactNumber(v); };
  // LAMMPS's bounds: xlo_bound = xlo + min(0, xy), xhi_bound = xhi + max(0, xy), xlo = 0. The box
  // numbers are written as long doubles (21 digits), which readLammpsDump parses and combines
  // in long double: every double comes back, and so does L1 from L1 + xy.
  auto ld = [](long double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.21Lg", v);
    return std::string(buf);
  };
  const long double L1 = c.L[0], xy = c.offset;
  const std::string xlo = ld(std::min(0.0L, xy)), xhi = ld(L1 + std::max(0.0L, xy));
  out << "ITEM: TIME\n" << x(snap.time) << "\nITEM: TIMESTEP\n" << snap.step << "\nITEM: NUMBER OF ATOMS\n" << n
      << "\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
      << xlo << " " << xhi << " " << ld(xy) << "\n0 " << ld(c.L[1]) << " 0\n0 " << ld(c.L[2]) << " 0\n"
      << "ITEM: ATOMS id type radius x y z" << (haveV ? " vx vy vz" : "") << " contacts rattler\n";
  for (size_t i = 0; i < n; ++i) {
    const Vec3& r = snap.positions[i];
    out << i + 1 << " 1 0.5 " << x(r[0]) << " " << x(r[1]) << " " << x(r[2]) << " ";
    if (haveV) {
      const Vec3& v = snap.velocities[i];
      out << x(v[0]) << " " << x(v[1]) << " " << x(v[2]) << " ";
    }
    out << net.count[i] << " " << (net.count[i] == 0 ? 1 : 0) << "\n";
  }
}

}  // namespace bp::io
