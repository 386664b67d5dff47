// HDF5 files for checkpoints and large results, readable as they are from Python
// (h5py), MATLAB (h5read) and the HDF5 tools (docs/file-formats.md):
//   - datasets are 64-bit IEEE doubles, 1-D or 2-D, row-major (C order): a 2-D
//     dataset of shape (rows, cols) is h5py's array[rows, cols]; MATLAB's h5read
//     returns its transpose (cols x rows);
//   - names carry the unit as everywhere in hdisim (`z_m`, `p_Pa`), and every dataset
//     written here also has a string attribute `unit` when one is given;
//   - groups nest with '/' ("state/velocity"); parents are created as needed.
// Writing goes to a temporary file renamed over the target on commit()
// (io/atomic_file.hpp): a run killed during a write leaves the previous file intact.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "hdisim/io/atomic_file.hpp"

namespace hdisim::io {

// Every error is a std::runtime_error "FILE: error: ..." naming the dataset or
// attribute and what HDF5 reported. Readers and writers may be used from several
// threads at once: every call holds one process-wide lock (Debian's HDF5 is built
// without its thread-safety option).

// A 2-D dataset read back: values row-major, values[r * cols + c].
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> values;
};

class Hdf5Writer {
 public:
  // Builds the file in memory; nothing touches `file` until commit(), which writes it
  // to a temporary next to `file` and renames that over it.
  explicit Hdf5Writer(std::filesystem::path file);
  ~Hdf5Writer();  // without commit(): the temporary is deleted, `file` untouched
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void group(const std::string& path);
  void write(const std::string& path, std::span<const double> values, const std::string& unit = "");
  // Row-major: values.size() must be rows * cols.
  void write(const std::string& path, std::span<const double> values, std::size_t rows, std::size_t cols,
             const std::string& unit = "");
  // 64-bit integers, row-major (mesh connectivity: node indices).
  void write(const std::string& path, std::span<const std::int64_t> values, std::size_t rows, std::size_t cols);
  // Attributes of an existing group or dataset ("/" is the file's root group).
  void attribute(const std::string& object, const std::string& name, std::int64_t value);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);

  // Closes the file, syncs it and renames it over the target. Throws on failure
  // (the target is then untouched). The writer is done afterwards.
  void commit();

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  AtomicReplacement replacement_;
  std::int64_t id_ = -1;  // hid_t of the open temporary
};

class Hdf5Reader {
 public:
  explicit Hdf5Reader(std::filesystem::path file);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const;  // a group or dataset
  // Names in a group, in the file's (alphabetical) order.
  std::vector<std::string> members(const std::string& group = "/") const;
  std::vector<std::size_t> shape(const std::string& dataset) const;
  std::vector<double> read(const std::string& dataset) const;  // 1-D only
  Matrix read_matrix(const std::string& dataset) const;          // 2-D only
  std::int64_t integer_attribute(const std::string& object, const std::string& name) const;
  double real_attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::int64_t id_ = -1;
};

}  // namespace hdisim::io
