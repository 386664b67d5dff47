#include "hdisim/results/run_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "hdisim/signal/spectrum.hpp"

namespace hdisim {

const std::vector<std::string>& signal_statistic_names() {
  static const std::vector<std::string> names = {"mean", "rms", "peak_to_peak", "first_tenth_peak_to_peak",
                                                 "last_tenth_peak_to_peak", "min", "max"};
  return names;
}

io::Json signal_statistics(const std::vector<double>& x, double dt) {
  double mean = 0, lo = INFINITY, hi = -INFINITY;
  for (double v : x) {
    mean += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  mean /= double(x.size());
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double rms = std::sqrt(var / double(x.size()));
  std::vector<io::Json> peaks;
  if (x.size() >= 8 && hi > lo)
    for (const auto& p : signal::dominant_peaks(x, dt))
      peaks.push_back(io::Json().set("f_Hz", p.f_Hz).set("amplitude", p.amplitude));
  // Peak-to-peak over the first and the last tenth of the run.
  auto pp = [&](std::size_t from, std::size_t to) {
    double a = INFINITY, b = -INFINITY;
    for (std::size_t k = from; k < to; ++k) a = std::min(a, x[k]), b = std::max(b, x[k]);
    return to > from ? b - a : 0.0;
  };
  const std::size_t tenth = std::max<std::size_t>(1, x.size() / 10);
  const double values[] = {mean, rms, hi - lo, pp(0, tenth), pp(x.size() - tenth, x.size()), lo, hi};
  io::Json j;
  for (std::size_t k = 0; k < signal_statistic_names().size(); ++k) j.set(signal_statistic_names()[k], values[k]);
  return j.set("peaks", io::Json::array(std::move(peaks)));
}

io::Json history_statistics(const HistoryTable& h, double dt, const std::filesystem::path& spectra_csv) {
  std::vector<io::Column> cols;
  // A signal that is not defined for this case (no transducer) stays out of the spectra.
  for (const auto& name : history_signals()) {
    const auto& v = h.column(name);
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) cols.push_back({name, v});
  }
  io::Json signals;
  if (h.rows() >= 8) {
    signal::write_spectra_csv(spectra_csv, dt, cols);
    for (const auto& col : cols)
      signals.set(col.name, signal_statistics(std::vector<double>(col.values.begin(), col.values.end()), dt));
  }
  return signals;
}

}  // namespace hdisim
