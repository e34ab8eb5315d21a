// Thin RAII and typed helpers over the HDF5 C API, private to the io library.
//
// Every failing HDF5 call becomes an h5::Error whose what() is one line: the operation,
// the object path and HDF5's innermost message. HDF5's own error printing is switched off
// (silenceErrors) so nothing reaches stderr.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace bp::io::h5 {

/// A failed HDF5 operation or an invalid file structure; what() is one line, without the
/// file name (the caller prefixes it).
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Switches off HDF5's automatic error-stack printing (idempotent).
void silenceErrors();
/// The most specific message on the current HDF5 error stack, one line ("" if empty).
std::string lastMessage();

/// Owns an HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), close_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now and returns the close status (a file close can fail on the final flush).
  herr_t close() {
    herr_t r = 0;
    if (id_ >= 0 && close_) r = close_(id_);
    id_ = -1;
    return r;
  }

 private:
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// Throw Error("what: <HDF5 message>") when an identifier or status is negative.
hid_t check(hid_t id, const std::string& what);
herr_t check(herr_t status, const std::string& what);

/// Absolute path of an object ("/particles/all"), or "?" if unknown.
std::string nameOf(hid_t obj);
/// nameOf(loc) + "/" + name, without a doubled slash.
std::string pathOf(hid_t loc, const std::string& name);

// ---- groups ----
Handle createGroup(hid_t loc, const std::string& name);
Handle openGroup(hid_t loc, const std::string& name);
/// True if `path` (relative to loc, may contain '/') names an existing link; every
/// intermediate component is checked, so a missing parent is not an error.
bool exists(hid_t loc, const std::string& path);
/// True if loc has an attribute `name`.
bool hasAttr(hid_t obj, const std::string& name);

// ---- types: memory type (native) and file type (little-endian, fixed width) ----
template <class T>
struct Type;
// One row a type: T, its native memory type, its file type.
#define BEADPACK_H5_TYPE(T, MEM, FILE)            \
  template <>                                     \
  struct Type<T> {                                \
    static hid_t mem() { return MEM; }            \
    static hid_t file() { return FILE; }          \
  };
BEADPACK_H5_TYPE(double, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE)
BEADPACK_H5_TYPE(int64_t, H5T_NATIVE_INT64, H5T_STD_I64LE)
BEADPACK_H5_TYPE(uint64_t, H5T_NATIVE_UINT64, H5T_STD_U64LE)
BEADPACK_H5_TYPE(int32_t, H5T_NATIVE_INT32, H5T_STD_I32LE)
BEADPACK_H5_TYPE(uint32_t, H5T_NATIVE_UINT32, H5T_STD_U32LE)
BEADPACK_H5_TYPE(uint8_t, H5T_NATIVE_UINT8, H5T_STD_U8LE)
#undef BEADPACK_H5_TYPE

// ---- datasets ----
/// Writes a contiguous dataset of the given shape (a zero extent gives an empty dataset).
template <class T>
void writeDataset(hid_t loc, const std::string& name, const T* data,
                  const std::vector<hsize_t>& dims);
/// The shape of dataset loc/name.
std::vector<hsize_t> datasetShape(hid_t loc, const std::string& name);
/// Checks the shape of dataset loc/name against `dims` (a negative entry accepts any
/// extent) and returns it; throws Error naming both shapes on a mismatch.
std::vector<hsize_t> checkShape(hid_t loc, const std::string& name,
                                const std::vector<long long>& dims);
/// Reads dataset loc/name whole, after checking its shape against `dims`, where a
/// negative entry accepts any extent; the actual shape is returned in `shape`.
template <class T>
std::vector<T> readDataset(hid_t loc, const std::string& name, const std::vector<long long>& dims,
                           std::vector<hsize_t>* shape = nullptr);

// ---- attributes ----
template <class T>
void writeAttr(hid_t obj, const std::string& name, T value);
template <class T>
void writeAttrArray(hid_t obj, const std::string& name, const T* data, size_t n);
/// A scalar fixed-length UTF-8 string attribute (NUL-terminated; h5py reads it as bytes,
/// h5dump and the H5MD tools as text).
void writeStringAttr(hid_t obj, const std::string& name, const std::string& value);
/// A 1-D array of fixed-length UTF-8 strings (the longest sets the length).
void writeStringArrayAttr(hid_t obj, const std::string& name,
                          const std::vector<std::string>& values);

/// Reads a one-element numeric attribute (scalar or shape [1]).
template <class T>
T readAttr(hid_t obj, const std::string& name);
/// Reads a numeric attribute of exactly n elements.
template <class T>
std::vector<T> readAttrArray(hid_t obj, const std::string& name, size_t n);
/// Reads a string attribute (fixed or variable length, scalar or [1]).
std::string readStringAttr(hid_t obj, const std::string& name);
/// Reads a string-array attribute (fixed or variable length).
std::vector<std::string> readStringArrayAttr(hid_t obj, const std::string& name);

}  // namespace bp::io::h5
