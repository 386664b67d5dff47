#include "disk_profile_common/track.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hdisim/text.hpp"

namespace hdisim::disk_track {

namespace {

std::string number(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

}  // namespace

Track read_track_csv(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(name + ": error: cannot read the track file (expected a CSV with header s_m,z_m)");
  auto fail = [&](std::size_t line, const std::string& what) {
    throw std::invalid_argument(name + ":" + std::to_string(line) + ": error: " + what);
  };
  Track t;
  text::CsvRows rows(in);
  std::size_t number_of_line = 0;
  bool header_seen = false;
  while (rows.next()) {
    number_of_line = rows.line();
    const std::string& row = rows.text();
    const auto& fields = rows.cells();
    if (!header_seen) {
      header_seen = true;
      double probe = 0;
      if (text::parse_number(fields[0], probe))
        fail(number_of_line, "missing header: the first row must name the columns s_m,z_m (down-track position and "
                             "height, metres), got '" + row + "'");
      if (fields.size() != 2 || fields[0] != "s_m" || fields[1] != "z_m")
        fail(number_of_line, "header '" + row + "': expected exactly the columns s_m,z_m (down-track position and "
                             "height in metres; other units are not converted, rewrite the file in SI)");
      continue;
    }
    if (fields.size() != 2)
      fail(number_of_line, "expected 2 values (s_m,z_m), got " + std::to_string(fields.size()) + ": '" + row + "'");
    double s = 0, z = 0;
    if (!text::parse_number(fields[0], s) || !std::isfinite(s))
      fail(number_of_line, "s_m: expected a finite number, got '" + fields[0] + "'");
    if (!text::parse_number(fields[1], z) || !std::isfinite(z))
      fail(number_of_line, "z_m: expected a finite number, got '" + fields[1] + "'");
    if (!t.s_m.empty() && !(s > t.s_m.back()))
      fail(number_of_line, "s_m must increase strictly down the file: " + number(s) + " follows " +
                               number(t.s_m.back()));
    t.s_m.push_back(s);
    t.z_m.push_back(z);
  }
  if (in.bad()) throw std::invalid_argument(name + ": error: read error");
  if (!header_seen) throw std::invalid_argument(name + ": error: empty track file (expected a header s_m,z_m and at least 2 rows)");
  if (t.s_m.size() < 2)
    fail(rows.line(), "a track needs at least 2 rows, got " + std::to_string(t.s_m.size()));
  return t;
}

double mean(std::span<const double> v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / double(v.size());
}

double rms_about_mean(std::span<const double> v) {
  const double m = mean(v);
  double sum = 0;
  for (double x : v) sum += (x - m) * (x - m);
  return v.empty() ? 0.0 : std::sqrt(sum / double(v.size()));
}

double upstream_arc_m(const DiskMotion& motion, double length_m, double x_m, double y_m) {
  // Same decomposition as the disk velocity (framework core/disk_velocity.cpp): the
  // point's radial and upstream-tangential distances from the disk centre's line.
  const double s = motion.skew_rad;
  const double ax = 0.5 * length_m - x_m;  // toward the leading edge
  const double radial = motion.radius_m + y_m * std::cos(s) - ax * std::sin(s);
  const double upstream = ax * std::cos(s) + y_m * std::sin(s);
  return motion.radius_m * std::atan2(upstream, radial);
}

TrackSampler::TrackSampler(Track track, End end, double offset_s_m, double scale, std::string name)
    : track_(std::move(track)), end_(end), offset_(offset_s_m), scale_(scale), name_(std::move(name)) {
  const std::size_t n = track_.s_m.size();
  if (n < 2) throw std::invalid_argument(name_ + ": a track needs at least 2 samples");
  const double span = track_.s_m.back() - track_.s_m.front();
  spacing_ = span / double(n - 1);
  period_ = span + spacing_;  // periodic: sample n would be sample 0 again
  uniform_ = true;
  for (std::size_t k = 1; k < n && uniform_; ++k)
    uniform_ = std::abs(track_.s_m[k] - track_.s_m[k - 1] - spacing_) <= 1e-9 * spacing_;
}

void TrackSampler::bind(const SurfaceGrid& grid, const DiskMotion& motion) {
  speed_ = 2.0 * M_PI * motion.radius_m * motion.rpm / 60.0;
  const double length = grid.x_m.empty() ? 0.0 : grid.x_m.back();
  offsets_.assign(grid.size(), 0.0);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i)
      offsets_[j * grid.nx + i] = upstream_arc_m(motion, length, grid.x_m[i], grid.y_m[j]);
  const double most_downstream = offsets_.empty() ? 0.0 : *std::min_element(offsets_.begin(), offsets_.end());
  for (double& a : offsets_) a -= most_downstream;
  max_offset_ = offsets_.empty() ? 0.0 : *std::max_element(offsets_.begin(), offsets_.end());
}

double TrackSampler::position_m(std::size_t node, double t_s) const {
  return track_.s_m.front() + offset_ + speed_ * t_s + offsets_[node];
}

double TrackSampler::at(double s_m, double t_s) const {
  const auto& s = track_.s_m;
  const auto& z = track_.z_m;
  const std::size_t n = s.size();
  double u = s_m - s.front();
  if (end_ == End::Repeat) {
    u = std::fmod(u, period_);
    if (u < 0) u += period_;
  } else if (u < 0 || s_m > s.back()) {
    throw std::runtime_error(name_ + ": the track covers s_m in [" + number(s.front()) + ", " + number(s.back()) +
                             "] but at t = " + number(t_s) + " s the slider needs s_m = " + number(s_m) +
                             " (track speed " + number(speed_) + " m/s); use a longer track, a shorter run, or "
                             "end = \"repeat\"");
  }
  // Segment k spans [k, k+1) in sample spacings; the last one (periodic only) closes the loop.
  std::size_t k = 0;
  if (uniform_) {
    k = std::min(std::size_t(u / spacing_), n - 1);
  } else {
    const auto it = std::upper_bound(s.begin(), s.end(), s.front() + u);
    k = std::size_t(it - s.begin()) - 1;
  }
  if (k >= n - 1) {
    if (end_ != End::Repeat) return z.back();  // exactly at the last sample
    const double w = (u - (s.back() - s.front())) / spacing_;
    return z.back() + std::clamp(w, 0.0, 1.0) * (z.front() - z.back());
  }
  const double w = (u - (s[k] - s.front())) / (s[k + 1] - s[k]);
  return z[k] + std::clamp(w, 0.0, 1.0) * (z[k + 1] - z[k]);
}

void TrackSampler::height(double t_s, std::span<double> z_disk_m) const {
  if (z_disk_m.size() != offsets_.size())
    throw std::logic_error(name_ + ": height() for " + std::to_string(z_disk_m.size()) + " nodes, bound to " +
                           std::to_string(offsets_.size()));
  if (end_ == End::Error) {  // one message about the whole slider, before any node
    at(track_.s_m.front() + offset_ + speed_ * t_s, t_s);
    at(track_.s_m.front() + offset_ + speed_ * t_s + max_offset_, t_s);
  }
  for (std::size_t k = 0; k < offsets_.size(); ++k) z_disk_m[k] = scale_ * at(position_m(k, t_s), t_s);
}

}  // namespace hdisim::disk_track
