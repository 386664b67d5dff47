#include "hdisim/dynamics/history.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hdisim/text.hpp"

namespace hdisim {

const std::vector<std::string>& history_columns() {
  static const std::vector<std::string> names = {
      "t_s",          "fh_min_m",     "fh_tec_m",     "fh_transducer_m", "z_m",       "pitch_rad",
      "roll_rad",     "x_m",          "y_m",          "yaw_rad",         "down_track_m", "off_track_m",
      "air_load_N",   "contact_N",    "adhesion_N",   "friction_x_N",    "friction_y_N", "shear_x_N",
      "shear_y_N",    "z_disk_tec_m", "dt_s",         "coupling_iterations_1"};
  return names;
}

std::vector<std::string> history_signals() {
  std::vector<std::string> s;
  for (const auto& n : history_columns())
    if (n != "t_s" && n != "dt_s" && n != "coupling_iterations_1") s.push_back(n);
  return s;
}

void track_displacement(const SliderCase& c, double x, double y, double yaw, double& down, double& off) {
  // C = (L, 0) relative to G; small yaw turns it by yaw about z.
  const double L = c.grid().x_m.back();
  const double rx = L - c.body.centre_x_m, ry = -c.body.centre_y_m;
  const double X = x - ry * yaw, Y = y + rx * yaw;
  // The disk moves along (cos psi, -sin psi) in the slider frame (positive skew: -y);
  // off-track is across it, toward the OD: (sin psi, cos psi).
  const double cs = std::cos(c.disk.skew_rad), sn = std::sin(c.disk.skew_rad);
  down = cs * X - sn * Y;
  off = sn * X + cs * Y;
}

std::vector<double> history_row(const StepperState& s, const ForceRecord& r, const SliderCase& c, int iterations,
                                double substep_s) {
  double down = 0, off = 0;
  track_displacement(c, s.q[3], s.q[4], s.q[5], down, off);
  const SurfaceLoads& sl = r.surface;
  return {s.t_s,
          r.fh_min_m,
          r.attitude.fh_m,
          r.fh_transducer_m,
          s.q[0],
          s.q[1],
          s.q[2],
          s.q[3],
          s.q[4],
          s.q[5],
          down,
          off,
          r.air.fz_N,
          sl.contact.fz_N,
          sl.adhesion.fz_N,
          sl.friction.fx_N,
          sl.friction.fy_N,
          r.air.fx_N,
          r.air.fy_N,
          r.z_disk_tec_m,
          substep_s,
          double(iterations)};
}

HistoryWriter::HistoryWriter(const std::filesystem::path& file, long keep_rows) : file_(file) {
  if (keep_rows < 0) {
    f_ = std::fopen(file.c_str(), "w");
    if (!f_) throw std::runtime_error(file.string() + ": cannot write (" + std::strerror(errno) + ")");
    const auto& names = history_columns();
    for (std::size_t k = 0; k < names.size(); ++k) std::fprintf(f_, "%s%s", k ? "," : "", names[k].c_str());
    std::fprintf(f_, "\n");
    if (std::fflush(f_) != 0) throw std::runtime_error(file.string() + ": write failed (" + std::strerror(errno) + ")");
    return;
  }
  // Resume: keep the header and the first keep_rows rows; a run killed after its last
  // checkpoint may have written more, which the resumed run writes again. The rows
  // beyond are cut off in place (truncate), not rewritten: a rewrite that fails on a
  // full disk would lose the rows the checkpoint needs.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the history to resume");
  std::string line;
  std::uintmax_t kept_bytes = 0;
  long n = -1;
  while (n < keep_rows && std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline: cut short by a failed write
    kept_bytes += line.size() + 1;
    ++n;
  }
  if (n < keep_rows)
    throw std::runtime_error(file.string() + ": has " + std::to_string(n) + " rows, the checkpoint expects " +
                             std::to_string(keep_rows));
  in.close();
  std::error_code ec;
  std::filesystem::resize_file(file, kept_bytes, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot cut the history to the checkpoint's rows (" + ec.message() + ")");
  f_ = std::fopen(file.c_str(), "a");
  if (!f_) throw std::runtime_error(file.string() + ": cannot write (" + std::strerror(errno) + ")");
  rows_ = keep_rows;
}

HistoryWriter::~HistoryWriter() {
  if (f_) std::fclose(f_);
}

void HistoryWriter::append(const std::vector<double>& row) {
  for (std::size_t k = 0; k < row.size(); ++k) std::fprintf(f_, "%s%.12g", k ? "," : "", row[k]);
  std::fprintf(f_, "\n");
  if (std::fflush(f_) != 0) throw std::runtime_error(file_.string() + ": write failed (" + std::strerror(errno) + ")");
  ++rows_;
}

const std::vector<double>& HistoryTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return columns[k];
  throw std::out_of_range("history has no column " + name);
}

HistoryTable read_history(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  HistoryTable t;
  text::CsvRows rows(in, /*skip_comments=*/false);
  if (!rows.next()) throw std::runtime_error(file.string() + ": empty");
  t.names = rows.cells();
  t.columns.resize(t.names.size());
  while (rows.next()) {
    const auto& cells = rows.cells();
    for (std::size_t k = 0; k < t.names.size(); ++k) {
      double v = 0;
      if (k >= cells.size() || !text::parse_number(cells[k], v))
        throw std::runtime_error(file.string() + ":" + std::to_string(rows.line()) + ": not a number in column " +
                                 t.names[k]);
      t.columns[k].push_back(v);
    }
  }
  return t;
}

}  // namespace hdisim
