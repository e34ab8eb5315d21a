#include "hdf5_util.h"

#include <algorithm>
#include <cstring>
#include <memory>

namespace bp::io::h5 {

namespace {
// No HDF5 clean-up at exit: after a write that failed (ENOSPC, EFBIG) the file cannot be
// closed, stays in HDF5's list, and H5_term_library segfaults on it at exit (docs/exit-codes.md, "Outputs: the output guard").
// Every file is closed explicitly, so there is nothing for the clean-up to do. Must run
// before any other HDF5 call: a static initialiser of the only library that links HDF5.
const int kNoAtExit = (H5dont_atexit(), 0);
}  // namespace

void silenceErrors() {
  (void)kNoAtExit;
  // Per error stack; with the serial library there is one, so once is enough, but the call
  // is cheap and makes every entry point safe on its own.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

namespace {
herr_t firstMessage(unsigned n, const H5E_error2_t* err, void* data) {
  if (n == 0 && err && err->desc) *static_cast<std::string*>(data) = err->desc;
  return 0;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
}  // namespace

std::string lastMessage() {
  std::string msg;
  // Walk from the innermost error outwards; the first entry says what actually failed
  // (e.g. "truncated file: eof = ..."), the outer ones only name the API call.
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, firstMessage, &msg);
  return oneLine(msg);
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) {
    std::string msg = lastMessage();
    throw Error(msg.empty() ? what : what + " (" + msg + ")");
  }
  return id;
}

herr_t check(herr_t status, const std::string& what) {
  if (status < 0) {
    std::string msg = lastMessage();
    throw Error(msg.empty() ? what : what + " (" + msg + ")");
  }
  return status;
}

std::string nameOf(hid_t obj) {
  ssize_t len = H5Iget_name(obj, nullptr, 0);
  if (len <= 0) return "?";
  std::string s(size_t(len) + 1, '\0');
  H5Iget_name(obj, s.data(), s.size());
  s.resize(size_t(len));
  return s;
}

std::string pathOf(hid_t loc, const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  std::string base = nameOf(loc);
  if (base == "/") return "/" + name;
  return base + "/" + name;
}

Handle createGroup(hid_t loc, const std::string& name) {
  hid_t g = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  return Handle(check(g, "cannot create group " + pathOf(loc, name)), H5Gclose);
}

Handle openGroup(hid_t loc, const std::string& name) {
  hid_t g = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
  return Handle(check(g, "cannot open group " + pathOf(loc, name)), H5Gclose);
}

bool exists(hid_t loc, const std::string& path) {
  // H5Lexists fails (rather than returning false) when an intermediate group is missing,
  // so test the components one by one.
  std::string prefix = path.size() && path[0] == '/' ? "/" : "";
  size_t start = prefix.size();
  while (start <= path.size()) {
    size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    if (end > start) {
      prefix += path.substr(start, end - start);
      htri_t r = H5Lexists(loc, prefix.c_str(), H5P_DEFAULT);
      if (r <= 0) return false;
      // A link that is not an object (dangling soft link) does not count.
      if (H5Oexists_by_name(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      prefix += "/";
    }
    start = end + 1;
  }
  return true;
}

bool hasAttr(hid_t obj, const std::string& name) {
  return H5Aexists(obj, name.c_str()) > 0;
}

// ---- datasets ----

template <class T>
void writeDataset(hid_t loc, const std::string& name, const T* data,
                  const std::vector<hsize_t>& dims) {
  std::vector<hsize_t> d(dims);
  hsize_t count = 1;
  for (hsize_t x : d) count *= x;
  Handle space(check(H5Screate_simple(int(d.size()), d.data(), nullptr), "cannot create dataspace"),
               H5Sclose);
  const std::string what = "cannot write " + pathOf(loc, name);
  Handle ds(check(H5Dcreate2(loc, name.c_str(), Type<T>::file(), space, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT),
                  what),
            H5Dclose);
  if (count > 0) check(H5Dwrite(ds, Type<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
}

std::vector<hsize_t> datasetShape(hid_t loc, const std::string& name) {
  const std::string path = pathOf(loc, name);
  if (!exists(loc, name)) throw Error("missing dataset " + path);
  Handle ds(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "cannot open dataset " + path),
            H5Dclose);
  Handle space(check(H5Dget_space(ds), "cannot read the shape of " + path), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw Error("cannot read the shape of " + path);
  std::vector<hsize_t> shape(static_cast<size_t>(rank));
  if (rank > 0)
    check(H5Sget_simple_extent_dims(space, shape.data(), nullptr),
          "cannot read the shape of " + path);
  return shape;
}

namespace {
std::string shapeString(const std::vector<hsize_t>& s) {
  std::string out = "[";
  for (size_t k = 0; k < s.size(); ++k) out += (k ? ", " : "") + std::to_string(s[k]);
  return out + "]";
}
std::string shapeString(const std::vector<long long>& s) {
  std::string out = "[";
  size_t k = 0;
  for (long long x : s) out += (k++ ? ", " : "") + (x < 0 ? std::string("*") : std::to_string(x));
  return out + "]";
}
}  // namespace

std::vector<hsize_t> checkShape(hid_t loc, const std::string& name,
                                const std::vector<long long>& dims) {
  std::vector<hsize_t> shape = datasetShape(loc, name);
  bool ok = shape.size() == dims.size();
  for (size_t k = 0; ok && k < dims.size(); ++k)
    if (dims[k] >= 0 && shape[k] != hsize_t(dims[k])) ok = false;
  if (!ok)
    throw Error(pathOf(loc, name) + " has shape " + shapeString(shape) + ", expected " +
                shapeString(dims));
  return shape;
}

template <class T>
std::vector<T> readDataset(hid_t loc, const std::string& name, const std::vector<long long>& dims,
                           std::vector<hsize_t>* shapeOut) {
  std::vector<hsize_t> shape = checkShape(loc, name, dims);
  hsize_t count = 1;
  for (hsize_t x : shape) count *= x;
  if (shapeOut) *shapeOut = shape;
  std::vector<T> out(static_cast<size_t>(count));
  if (count > 0) {
    const std::string path = pathOf(loc, name);
    Handle ds(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "cannot open dataset " + path),
              H5Dclose);
    check(H5Dread(ds, Type<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "cannot read " + path);
  }
  return out;
}

#define BEADPACK_DATASET(T)                                                                        \
  template void writeDataset<T>(hid_t, const std::string&, const T*, const std::vector<hsize_t>&); \
  template std::vector<T> readDataset<T>(hid_t, const std::string&, const std::vector<long long>&, \
                                         std::vector<hsize_t>*);
BEADPACK_DATASET(double)
BEADPACK_DATASET(int64_t)
BEADPACK_DATASET(uint64_t)
BEADPACK_DATASET(int32_t)
BEADPACK_DATASET(uint32_t)
BEADPACK_DATASET(uint8_t)
#undef BEADPACK_DATASET

// ---- attributes ----

namespace {
Handle createAttr(hid_t obj, const std::string& name, hid_t type, hid_t space) {
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  return Handle(check(a, "cannot create attribute " + name + " of " + nameOf(obj)), H5Aclose);
}

Handle openAttr(hid_t obj, const std::string& name) {
  if (!hasAttr(obj, name)) throw Error("missing attribute " + name + " of " + nameOf(obj));
  hid_t a = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  return Handle(check(a, "cannot open attribute " + name + " of " + nameOf(obj)), H5Aclose);
}

hssize_t attrPoints(hid_t attr, const std::string& what) {
  Handle space(check(H5Aget_space(attr), what), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) throw Error(what);
  return n;
}

/// A fixed-length, NUL-terminated UTF-8 string type holding `length` bytes of text.
/// Fixed rather than variable length: the text then sits in the (checksummed) object
/// header instead of the global heap, which HDF5 does not checksum and which, when
/// damaged, crashes the library inside H5Aread.
Handle utf8String(size_t length) {
  Handle t(check(H5Tcopy(H5T_C_S1), "cannot create a string type"), H5Tclose);
  check(H5Tset_size(t, length + 1), "cannot create a string type");
  check(H5Tset_strpad(t, H5T_STR_NULLTERM), "cannot create a string type");
  check(H5Tset_cset(t, H5T_CSET_UTF8), "cannot create a string type");
  return t;
}
}  // namespace

template <class T>
void writeAttr(hid_t obj, const std::string& name, T value) {
  Handle space(check(H5Screate(H5S_SCALAR), "cannot create dataspace"), H5Sclose);
  Handle a = createAttr(obj, name, Type<T>::file(), space);
  check(H5Awrite(a, Type<T>::mem(), &value),
        "cannot write attribute " + name + " of " + nameOf(obj));
}

template <class T>
void writeAttrArray(hid_t obj, const std::string& name, const T* data, size_t n) {
  hsize_t d = n;
  Handle space(check(H5Screate_simple(1, &d, nullptr), "cannot create dataspace"), H5Sclose);
  Handle a = createAttr(obj, name, Type<T>::file(), space);
  if (n > 0)
    check(H5Awrite(a, Type<T>::mem(), data),
          "cannot write attribute " + name + " of " + nameOf(obj));
}

void writeStringAttr(hid_t obj, const std::string& name, const std::string& value) {
  Handle type = utf8String(value.size());
  std::vector<char> buf(value.size() + 1, '\0');
  std::memcpy(buf.data(), value.data(), value.size());
  Handle space(check(H5Screate(H5S_SCALAR), "cannot create dataspace"), H5Sclose);
  Handle a = createAttr(obj, name, type, space);
  check(H5Awrite(a, type, buf.data()), "cannot write attribute " + name + " of " + nameOf(obj));
}

void writeStringArrayAttr(hid_t obj, const std::string& name,
                          const std::vector<std::string>& values) {
  size_t length = 0;
  for (const auto& v : values) length = std::max(length, v.size());
  Handle type = utf8String(length);
  std::vector<char> buf((length + 1) * values.size(), '\0');
  for (size_t k = 0; k < values.size(); ++k)
    std::memcpy(buf.data() + k * (length + 1), values[k].data(), values[k].size());
  hsize_t d = values.size();
  Handle space(check(H5Screate_simple(1, &d, nullptr), "cannot create dataspace"), H5Sclose);
  Handle a = createAttr(obj, name, type, space);
  if (!values.empty())
    check(H5Awrite(a, type, buf.data()), "cannot write attribute " + name + " of " + nameOf(obj));
}

template <class T>
T readAttr(hid_t obj, const std::string& name) {
  const std::string what = "cannot read attribute " + name + " of " + nameOf(obj);
  Handle a = openAttr(obj, name);
  if (attrPoints(a, what) != 1)
    throw Error("attribute " + name + " of " + nameOf(obj) + " is not a single value");
  Handle type(check(H5Aget_type(a), what), H5Tclose);
  H5T_class_t cls = H5Tget_class(type);
  if (cls != H5T_INTEGER && cls != H5T_FLOAT && cls != H5T_ENUM)
    throw Error("attribute " + name + " of " + nameOf(obj) + " is not numeric");
  T value{};
  check(H5Aread(a, Type<T>::mem(), &value), what);
  return value;
}

template <class T>
std::vector<T> readAttrArray(hid_t obj, const std::string& name, size_t n) {
  const std::string what = "cannot read attribute " + name + " of " + nameOf(obj);
  Handle a = openAttr(obj, name);
  hssize_t points = attrPoints(a, what);
  if (points != hssize_t(n))
    throw Error("attribute " + name + " of " + nameOf(obj) + " has " + std::to_string(points) +
                " values, expected " + std::to_string(n));
  Handle type(check(H5Aget_type(a), what), H5Tclose);
  H5T_class_t cls = H5Tget_class(type);
  if (cls != H5T_INTEGER && cls != H5T_FLOAT && cls != H5T_ENUM)
    throw Error("attribute " + name + " of " + nameOf(obj) + " is not numeric");
  std::vector<T> out(n);
  if (n > 0) check(H5Aread(a, Type<T>::mem(), out.data()), what);
  return out;
}

#define BEADPACK_ATTR(T)                                                        \
  template void writeAttr<T>(hid_t, const std::string&, T);                     \
  template void writeAttrArray<T>(hid_t, const std::string&, const T*, size_t); \
  template T readAttr<T>(hid_t, const std::string&);                            \
  template std::vector<T> readAttrArray<T>(hid_t, const std::string&, size_t);
BEADPACK_ATTR(double)
BEADPACK_ATTR(int64_t)
BEADPACK_ATTR(uint64_t)
BEADPACK_ATTR(int32_t)
BEADPACK_ATTR(uint32_t)
BEADPACK_ATTR(uint8_t)
#undef BEADPACK_ATTR

std::vector<std::string> readStringArrayAttr(hid_t obj, const std::string& name) {
  const std::string what = "cannot read attribute " + name + " of " + nameOf(obj);
  Handle a = openAttr(obj, name);
  Handle ftype(check(H5Aget_type(a), what), H5Tclose);
  if (H5Tget_class(ftype) != H5T_STRING)
    throw Error("attribute " + name + " of " + nameOf(obj) + " is not a string");
  const hssize_t n = attrPoints(a, what);
  std::vector<std::string> out;
  if (n == 0) return out;
  const htri_t variable = H5Tis_variable_str(ftype);
  check(herr_t(variable), what);
  Handle mtype(check(H5Tcopy(H5T_C_S1), what), H5Tclose);
  check(H5Tset_cset(mtype, H5Tget_cset(ftype)), what);
  if (variable > 0) {
    check(H5Tset_size(mtype, H5T_VARIABLE), what);
    std::vector<char*> p(static_cast<size_t>(n), nullptr);
    check(H5Aread(a, mtype, p.data()), what);
    for (char* s : p) out.emplace_back(s ? s : "");
    Handle space(check(H5Aget_space(a), what), H5Sclose);
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(mtype, space, H5P_DEFAULT, p.data());
#else
    H5Dvlen_reclaim(mtype, space, H5P_DEFAULT, p.data());
#endif
  } else {
    const size_t size = H5Tget_size(ftype);
    if (size == 0) throw Error(what);
    // Read as NUL-padded strings of the same size, then cut at the first NUL.
    check(H5Tset_size(mtype, size), what);
    check(H5Tset_strpad(mtype, H5T_STR_NULLPAD), what);
    std::vector<char> buf(size * size_t(n));
    check(H5Aread(a, mtype, buf.data()), what);
    for (hssize_t k = 0; k < n; ++k) {
      const char* s = buf.data() + size_t(k) * size;
      out.emplace_back(s, strnlen(s, size));
    }
  }
  return out;
}

std::string readStringAttr(hid_t obj, const std::string& name) {
  std::vector<std::string> v = readStringArrayAttr(obj, name);
  if (v.size() != 1)
    throw Error("attribute " + name + " of " + nameOf(obj) + " is not a single string");
  return v[0];
}

}  // namespace bp::io::h5
