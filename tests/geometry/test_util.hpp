// Helpers shared by the geometry tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdisim/geometry/abs_geometry.hpp"
#include "hdisim/geometry/geometry_error.hpp"

namespace hdisim::test {

// The slider of the ABS TOML tests, and the GeometryError (or "no error") of a text.
inline constexpr double kAbsL = 1e-3, kAbsB = 0.8e-3;
inline std::string abs_error(const std::string& text) {
  try {
    parse_abs_toml(text, "t.toml", kAbsL, kAbsB);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

inline std::filesystem::path source_dir() { return HDISIM_SOURCE_DIR; }
// CML-format files the project wrote itself (tests/data/cml/README.md).
inline std::filesystem::path cml_data() { return source_dir() / "tests" / "data" / "cml"; }

inline std::vector<double> read_numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (std::string tok; in >> tok;) v.push_back(std::stod(tok));
  return v;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + p.string());
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// gzip is part of every Debian system; going through it keeps zlib out of the build.
inline std::string read_gzip(const std::filesystem::path& p) {
  const std::string cmd = "gzip -dc '" + p.string() + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  if (pclose(f) != 0) throw std::runtime_error(cmd + " failed");
  return out;
}

// A file in a fresh temporary folder for the test.
inline std::filesystem::path temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hdisim_geometry_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto p = temp_path(name);
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// `text` with its 1-based line `line` replaced by `with`.
inline std::string replace_line(std::string text, int line, const std::string& with) {
  std::size_t start = 0;
  for (int k = 1; k < line; ++k) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.replace(start, end - start, with);
}

// Grid lines: cell sizes, the largest ratio of neighbouring cells, the cell at a
// coordinate, and the checks every built line must pass.
inline std::vector<double> spacings(const std::vector<double>& x) {
  std::vector<double> h;
  for (std::size_t k = 1; k < x.size(); ++k) h.push_back(x[k] - x[k - 1]);
  return h;
}

inline double max_neighbour_ratio(const std::vector<double>& x) {
  const auto h = spacings(x);
  double r = 1;
  for (std::size_t k = 1; k < h.size(); ++k) r = std::max(r, std::max(h[k] / h[k - 1], h[k - 1] / h[k]));
  return r;
}

// Spacing of the cell containing (or ending at) coordinate c.
inline double spacing_at(const std::vector<double>& x, double c) {
  const auto it = std::lower_bound(x.begin(), x.end(), c);
  const std::size_t k = std::clamp<std::size_t>(std::size_t(it - x.begin()), 1, x.size() - 1);
  return x[k] - x[k - 1];
}

inline void expect_valid(const std::vector<double>& x, std::size_t n, double lo, double hi) {
  ASSERT_EQ(x.size(), n);
  EXPECT_EQ(x.front(), lo);
  EXPECT_EQ(x.back(), hi);
  for (std::size_t k = 1; k < x.size(); ++k) ASSERT_LT(x[k - 1], x[k]) << "node " << k;
}

}  // namespace hdisim::test
