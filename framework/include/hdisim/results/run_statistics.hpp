// Statistics of a dynamic run's sampled signals: what summary.json's `signals` holds
// for each history column (docs/file-formats.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hdisim/dynamics/history.hpp"
#include "hdisim/io/json.hpp"

namespace hdisim {

// mean, rms (about the mean), peak_to_peak, first_tenth_peak_to_peak and
// last_tenth_peak_to_peak (the decay, or not, of a vibration: the seed's comparison
// with and without suspension damping), min, max, and `peaks` (the dominant
// sinusoids, signal/spectrum.hpp, with 8 samples or more of a signal that varies)
// of `x` sampled every `dt` seconds.
io::Json signal_statistics(const std::vector<double>& x, double dt);

// The scalar keys of signal_statistics, in its order (mean ... max; `peaks` aside).
const std::vector<std::string>& signal_statistic_names();

// Every signal of `history` defined for the case (finite throughout: no transducer, no
// transducer column), with 8 rows or more: writes their spectra to `spectra_csv` and
// returns {name: signal_statistics}; an empty object below 8 rows.
io::Json history_statistics(const HistoryTable& history, double dt, const std::filesystem::path& spectra_csv);

}  // namespace hdisim
