#include "hdisim/io/field_csv.hpp"

#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <stdexcept>

namespace hdisim::io {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_for_writing(const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  File f(std::fopen(file.c_str(), "w"));
  if (!f) throw std::runtime_error("cannot write " + file.string());
  return f;
}

void write_header(std::FILE* f, const std::vector<std::string>& names) {
  for (std::size_t k = 0; k < names.size(); ++k) std::fprintf(f, "%s%s", k ? "," : "", names[k].c_str());
  std::fputc('\n', f);
}

// Nine significant digits, printf's %.9g: below the solvers' tolerances, half the size
// of %.17g. By std::to_chars into a row buffer: fprintf's formatting was 5 % of a
// 257^2 steady run's CPU time (perf).
void append_value(std::string& row, double v, bool first) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  if (!first) row += ',';
  row.append(buf, r.ptr);
}

void write_row(std::FILE* f, std::string& row) {
  row += '\n';
  std::fwrite(row.data(), 1, row.size(), f);
  row.clear();
}

}  // namespace

void write_field_csv(const std::filesystem::path& file, const Grid& grid, const std::vector<Column>& columns) {
  for (const auto& c : columns)
    if (c.values.size() != grid.size())
      throw std::logic_error("field column '" + c.name + "' has " + std::to_string(c.values.size()) +
                             " values for " + std::to_string(grid.size()) + " nodes");
  auto f = open_for_writing(file);
  std::vector<std::string> names{"x_m", "y_m"};
  for (const auto& c : columns) names.push_back(c.name);
  write_header(f.get(), names);
  std::string row;
  for (std::size_t j = 0; j < grid.ny(); ++j)
    for (std::size_t i = 0; i < grid.nx(); ++i) {
      append_value(row, grid.x_m[i], true);
      append_value(row, grid.y_m[j], false);
      const std::size_t k = grid.index(i, j);
      for (const auto& c : columns) append_value(row, c.values[k], false);
      write_row(f.get(), row);
    }
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + file.string());
}

void write_table_csv(const std::filesystem::path& file, const std::vector<Column>& columns) {
  const std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
  for (const auto& c : columns)
    if (c.values.size() != rows) throw std::logic_error("table column '" + c.name + "' has a different length");
  auto f = open_for_writing(file);
  std::vector<std::string> names;
  for (const auto& c : columns) names.push_back(c.name);
  write_header(f.get(), names);
  std::string row;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < columns.size(); ++k) append_value(row, columns[k].values[r], k == 0);
    write_row(f.get(), row);
  }
  if (std::ferror(f.get())) throw std::runtime_error("error writing " + file.string());
}

}  // namespace hdisim::io
