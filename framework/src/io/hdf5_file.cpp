#include "hdisim/io/hdf5_file.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hdisim::io {

namespace fs = std::filesystem;

namespace {

// Debian's HDF5 is built without its thread-safety option: every call into the library
// (each public member below) holds this lock, so that cases solved in parallel threads
// (the Python module's thread pools) may write their checkpoints and snapshots at once.
std::recursive_mutex& hdf5_mutex() {
  static std::recursive_mutex m;
  return m;
}

// HDF5 prints its error stack to stderr by default; we report errors ourselves.
void quiet() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

// The most specific description on HDF5's error stack (then cleared), or "".
std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  const std::string reason = hdf5_reason();
  throw std::runtime_error(file.string() + ": error: " + what + (reason.empty() ? "" : " (HDF5: " + reason + ")"));
}

// Closes an HDF5 handle of any kind at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// True when every component of `path` exists as a link (H5Lexists fails on a
// missing parent, so each level is checked).
bool link_exists(hid_t file, const std::string& path) {
  if (path.empty() || path == "/") return true;
  std::string partial;
  std::size_t start = path[0] == '/' ? 1 : 0;
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const auto end = slash == std::string::npos ? path.size() : slash;
    if (end > start) {
      partial += "/" + path.substr(start, end - start);
      if (H5Lexists(file, partial.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

Handle link_creation() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

Handle utf8_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos || slash == 0 ? "/" : path.substr(0, slash);
}

void check_finite(const fs::path& file, const std::string& path, std::span<const double> values) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw std::runtime_error(file.string() + ": error: refusing to write dataset '" + path + "': value " +
                               std::to_string(k) + " is not finite (" + std::to_string(values[k]) + ")");
}

}  // namespace

// --- writer ---

// The file is built in memory (HDF5's core driver, no backing store) and its image
// written to the temporary by commit(), with our own checked writes. When HDF5 itself
// wrote to a full disk, its failed close left the file in its tables and the library's
// shutdown crashed on it (SIGSEGV in H5F__close_cb at exit, HDF5 1.10): a checkpoint
// that could not be written took the failure report's exit code with it.
Hdf5Writer::Hdf5Writer(fs::path file) : file_(std::move(file)), replacement_(file_) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  quiet();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (fapl.get() < 0 || H5Pset_fapl_core(fapl.get(), 1 << 20, /*backing_store=*/0) < 0)
    fail(file_, "cannot set up the in-memory file");
  id_ = H5Fcreate(replacement_.temporary().c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get());
  if (id_ < 0) fail(file_, "cannot create the in-memory file for " + replacement_.temporary().string());
}

Hdf5Writer::~Hdf5Writer() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ >= 0) H5Fclose(id_);  // in memory: nothing to write; the AtomicReplacement deletes any temporary
}

void Hdf5Writer::group(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  if (link_exists(id_, path)) return;
  Handle lcpl = link_creation();
  Handle g(H5Gcreate2(id_, path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(file_, "cannot create group '" + path + "'");
}

void Hdf5Writer::write(const std::string& path, std::span<const double> values, const std::string& unit) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  const hsize_t dims[1] = {values.size()};
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  check_finite(file_, path, values);
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle lcpl = link_creation();
  Handle d(H5Dcreate2(id_, path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(file_, "cannot create dataset '" + path + "'");
  if (!values.empty() && H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(file_, "cannot write dataset '" + path + "'");
  if (!unit.empty()) attribute(path, "unit", unit);
}

void Hdf5Writer::write(const std::string& path, std::span<const double> values, std::size_t rows, std::size_t cols,
                       const std::string& unit) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  if (values.size() != rows * cols)
    throw std::logic_error(file_.string() + ": dataset '" + path + "' has " + std::to_string(values.size()) +
                           " values for " + std::to_string(rows) + " x " + std::to_string(cols));
  check_finite(file_, path, values);
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  Handle lcpl = link_creation();
  Handle d(H5Dcreate2(id_, path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(file_, "cannot create dataset '" + path + "'");
  if (!values.empty() && H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(file_, "cannot write dataset '" + path + "'");
  if (!unit.empty()) attribute(path, "unit", unit);
}

void Hdf5Writer::write(const std::string& path, std::span<const std::int64_t> values, std::size_t rows,
                       std::size_t cols) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  if (values.size() != rows * cols)
    throw std::logic_error(file_.string() + ": dataset '" + path + "' has " + std::to_string(values.size()) +
                           " values for " + std::to_string(rows) + " x " + std::to_string(cols));
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  Handle lcpl = link_creation();
  Handle d(H5Dcreate2(id_, path.c_str(), H5T_STD_I64LE, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(file_, "cannot create dataset '" + path + "'");
  if (!values.empty() && H5Dwrite(d.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(file_, "cannot write dataset '" + path + "'");
}

namespace {

// Creates (or replaces) attribute `name` of `object` with one value of `file_type`.
void put_attribute(hid_t file, const fs::path& name_of_file, const std::string& object, const std::string& name,
                   hid_t file_type, hid_t memory_type, const void* value) {
  if (!link_exists(file, object))
    throw std::runtime_error(name_of_file.string() + ": error: cannot set attribute '" + name + "' of '" + object +
                             "': no such group or dataset");
  Handle obj(H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.ok()) fail(name_of_file, "cannot open '" + object + "' for attribute '" + name + "'");
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Awrite(a.get(), memory_type, value) < 0)
    fail(name_of_file, "cannot write attribute '" + name + "' of '" + object + "'");
}

}  // namespace

void Hdf5Writer::attribute(const std::string& object, const std::string& name, std::int64_t value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  put_attribute(id_, file_, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, double value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  if (!std::isfinite(value))
    throw std::runtime_error(file_.string() + ": error: refusing to write attribute '" + name + "' of '" + object +
                             "': not finite");
  put_attribute(id_, file_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": write after commit()");
  Handle type = utf8_string_type();
  const char* text = value.c_str();
  put_attribute(id_, file_, object, name, type.get(), type.get(), &text);
}

void Hdf5Writer::commit() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ < 0) throw std::logic_error(file_.string() + ": commit() twice");
  const hid_t id = id_;
  id_ = -1;
  std::vector<char> image;
  const bool flushed = H5Fflush(id, H5F_SCOPE_GLOBAL) >= 0;
  const ssize_t size = flushed ? H5Fget_file_image(id, nullptr, 0) : -1;
  if (size > 0) {
    image.resize(std::size_t(size));
    if (H5Fget_file_image(id, image.data(), image.size()) != size) image.clear();
  }
  H5Fclose(id);
  if (image.empty()) fail(file_, "cannot take the image of the in-memory file");
  std::FILE* f = std::fopen(replacement_.temporary().c_str(), "wb");
  if (!f)
    throw std::runtime_error(file_.string() + ": error: cannot create the temporary file " +
                             replacement_.temporary().string() + " (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(image.data(), 1, image.size(), f) == image.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed)
    throw std::runtime_error(file_.string() + ": error: cannot write the temporary file " +
                             replacement_.temporary().string() + " (" + std::strerror(ok ? errno : write_errno) + ")");
  replacement_.commit();
}

// --- reader ---

Hdf5Reader::Hdf5Reader(fs::path file) : file_(std::move(file)) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  quiet();
  std::error_code ec;
  if (!fs::is_regular_file(file_, ec)) throw std::runtime_error(file_.string() + ": error: no such file");
  if (H5Fis_hdf5(file_.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(file_.string() + ": error: not an HDF5 file");
  }
  id_ = H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id_ < 0) fail(file_, "cannot open the HDF5 file");
}

Hdf5Reader::~Hdf5Reader() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (id_ >= 0) H5Fclose(id_);
}

bool Hdf5Reader::exists(const std::string& path) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  return link_exists(id_, path);
}

std::vector<std::string> Hdf5Reader::members(const std::string& group) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  std::vector<std::string> names;
  if (!exists(group)) throw std::runtime_error(file_.string() + ": error: no group '" + group + "'");
  Handle g(H5Gopen2(id_, group.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(file_, "'" + group + "' is not a group");
  hsize_t index = 0;
  H5Literate(
      g.get(), H5_INDEX_NAME, H5_ITER_INC, &index,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
      },
      &names);
  return names;
}

namespace {

// Opens a numeric dataset, naming what the file has when it is missing.
Handle open_dataset(hid_t file, const fs::path& name, const std::string& path, const Hdf5Reader& reader) {
  if (!link_exists(file, path)) {
    std::string has;
    const std::string parent = parent_of(path);
    if (link_exists(file, parent)) {
      try {
        for (const auto& m : reader.members(parent)) has += (has.empty() ? "" : ", ") + m;
      } catch (const std::exception&) {
      }
    }
    throw std::runtime_error(name.string() + ": error: no dataset '" + path + "'" +
                             (has.empty() ? std::string() : " (" + parent + " has: " + has + ")"));
  }
  Handle d(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail(name, "'" + path + "' is not a dataset");
  Handle type(H5Dget_type(d.get()), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_FLOAT && c != H5T_INTEGER)
    throw std::runtime_error(name.string() + ": error: dataset '" + path + "' is not numeric");
  return d;
}

std::vector<hsize_t> dims_of(hid_t dataset) {
  Handle space(H5Dget_space(dataset), H5Sclose);
  const int n = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(std::size_t(n > 0 ? n : 0));
  if (n > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string t;
  for (auto d : dims) t += (t.empty() ? "" : " x ") + std::to_string(d);
  return dims.empty() ? "scalar" : t;
}

}  // namespace

std::vector<std::size_t> Hdf5Reader::shape(const std::string& dataset) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle d = open_dataset(id_, file_, dataset, *this);
  const auto dims = dims_of(d.get());
  return {dims.begin(), dims.end()};
}

std::vector<double> Hdf5Reader::read(const std::string& dataset) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle d = open_dataset(id_, file_, dataset, *this);
  const auto dims = dims_of(d.get());
  if (dims.size() != 1)
    throw std::runtime_error(file_.string() + ": error: dataset '" + dataset + "' is " + shape_text(dims) +
                             ", expected 1-D");
  std::vector<double> v(dims[0]);
  if (!v.empty() && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(file_, "cannot read dataset '" + dataset + "'");
  return v;
}

Matrix Hdf5Reader::read_matrix(const std::string& dataset) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle d = open_dataset(id_, file_, dataset, *this);
  const auto dims = dims_of(d.get());
  if (dims.size() != 2)
    throw std::runtime_error(file_.string() + ": error: dataset '" + dataset + "' is " + shape_text(dims) +
                             ", expected 2-D");
  Matrix m{dims[0], dims[1], std::vector<double>(dims[0] * dims[1])};
  if (!m.values.empty() && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.values.data()) < 0)
    fail(file_, "cannot read dataset '" + dataset + "'");
  return m;
}

namespace {

struct Attribute {
  Handle attr, type;
  H5T_class_t type_class;
};

Attribute open_attribute(hid_t file, const fs::path& name_of_file, const std::string& object, const std::string& name) {
  if (!link_exists(file, object))
    throw std::runtime_error(name_of_file.string() + ": error: no group or dataset '" + object + "' (for attribute '" +
                             name + "')");
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(name_of_file.string() + ": error: '" + object + "' has no attribute '" + name + "'");
  }
  Handle a(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) fail(name_of_file, "cannot open attribute '" + name + "' of '" + object + "'");
  Handle t(H5Aget_type(a.get()), H5Tclose);
  const H5T_class_t c = H5Tget_class(t.get());
  return {std::move(a), std::move(t), c};
}

}  // namespace

bool Hdf5Reader::has_attribute(const std::string& object, const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (!link_exists(id_, object)) return false;
  const htri_t r = H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
  H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

std::int64_t Hdf5Reader::integer_attribute(const std::string& object, const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Attribute a = open_attribute(id_, file_, object, name);
  if (a.type_class != H5T_INTEGER)
    throw std::runtime_error(file_.string() + ": error: attribute '" + name + "' of '" + object + "' is not an integer");
  std::int64_t v = 0;
  if (H5Aread(a.attr.get(), H5T_NATIVE_INT64, &v) < 0) fail(file_, "cannot read attribute '" + name + "'");
  return v;
}

double Hdf5Reader::real_attribute(const std::string& object, const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Attribute a = open_attribute(id_, file_, object, name);
  if (a.type_class != H5T_FLOAT && a.type_class != H5T_INTEGER)
    throw std::runtime_error(file_.string() + ": error: attribute '" + name + "' of '" + object + "' is not a number");
  double v = 0;
  if (H5Aread(a.attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(file_, "cannot read attribute '" + name + "'");
  return v;
}

std::string Hdf5Reader::string_attribute(const std::string& object, const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Attribute a = open_attribute(id_, file_, object, name);
  if (a.type_class != H5T_STRING)
    throw std::runtime_error(file_.string() + ": error: attribute '" + name + "' of '" + object + "' is not a string");
  if (H5Tis_variable_str(a.type.get()) > 0) {
    char* text = nullptr;
    Handle memory = utf8_string_type();
    if (H5Aread(a.attr.get(), memory.get(), &text) < 0) fail(file_, "cannot read attribute '" + name + "'");
    std::string v = text ? text : "";
    H5free_memory(text);
    return v;
  }
  // Fixed-length (as MATLAB's h5writeatt writes them).
  const std::size_t size = H5Tget_size(a.type.get());
  std::string v(size, '\0');
  if (H5Aread(a.attr.get(), a.type.get(), v.data()) < 0) fail(file_, "cannot read attribute '" + name + "'");
  v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
  while (!v.empty() && v.back() == ' ') v.pop_back();  // space-padded strings
  return v;
}

}  // namespace hdisim::io
