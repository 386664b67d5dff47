// PNG plots through tools/plot.py (matplotlib, Debian's /usr/bin/python3). Plotting
// is a side product: a failure is reported as a warning, never loses the data files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hdisim::io {

// Map of one column of a field CSV (write_field_csv) as a colour image on the
// slider's x-y plane. `title` and `label` (with the unit after scaling) are printed
// on the plot; values are multiplied by `scale` (1e9 to show metres as nm) and drawn
// on a logarithmic colour scale when `log_colour` (symmetric-log when some values
// are <= 0, as spacing in contact). A uniform field (contact pressure off contact) is
// drawn as such. `zoom_nonzero` adds a panel zoomed on where the field is non-zero
// (a contact patch a few um long would be a sliver on the whole slider). Returns false
// (after a warning on stderr) when the plot could not be made.
bool plot_field(const std::filesystem::path& csv, const std::string& column,
                const std::filesystem::path& png, const std::string& title, const std::string& label,
                double scale = 1.0, bool log_colour = false, bool zoom_nonzero = false);

// Several maps of one field CSV in one plotting process (the CSV read once), with the
// options of plot_field common to all. `diverging`: a signed field (a mode's film
// work) on a blue-white-red scale symmetric about zero, its zoom on where |value|
// exceeds 1 % of the largest.
struct FieldMap {
  std::string column;
  std::filesystem::path png;
  std::string title;
};
bool plot_fields(const std::filesystem::path& csv, const std::vector<FieldMap>& maps, const std::string& label,
                 double scale = 1.0, bool log_colour = false, bool zoom_nonzero = false, bool diverging = false);

// Time histories or any y-versus-x table: columns `ys` of a table CSV against `x`, in
// display units by their SI suffix (nm, urad, mN, ms), scaled errors (`*_error_1`) as
// magnitudes on a log axis.
bool plot_lines(const std::filesystem::path& csv, const std::string& x, const std::vector<std::string>& ys,
                const std::filesystem::path& png, const std::string& title, bool logx = false);

// A dynamic run in the layout of the seed paper's Fig. 3: time histories (left) and
// power spectra in dB against kHz (right) of minimum spacing, pitch, roll, down-track,
// off-track and contact force, from history.csv (t_s and the signals) and spectra.csv
// (f_Hz and <signal>2_per_Hz; signal::write_spectra_csv).
bool plot_dynamics(const std::filesystem::path& history_csv, const std::filesystem::path& spectra_csv,
                   const std::filesystem::path& png, const std::string& title);
// The same layout for the in-plane signals: x, y, yaw, friction (x, y), shear (x, y),
// the spectra on a logarithmic frequency axis (an 8 kHz suspension mode beside 1 MHz
// air-bearing modes).
bool plot_inplane(const std::filesystem::path& history_csv, const std::filesystem::path& spectra_csv,
                  const std::filesystem::path& png, const std::string& title);

// Several runs on common axes with a legend (comparison studies): each run is a folder
// holding history.csv and spectra.csv; one row per signal (history column names).
struct PlotRun {
  std::string label;
  std::filesystem::path dir;
};
bool plot_overlay(const std::vector<PlotRun>& runs, const std::vector<std::string>& signals,
                  const std::filesystem::path& png, const std::string& title, bool spectra = true);

// A disk track (CSV s_m, z_m) and its power spectrum (CSV f_Hz and one PSD column, in
// m^2/Hz at the disk speed `speed_m_s`), as the seed paper's Fig. 5.
bool plot_track(const std::filesystem::path& track_csv, const std::filesystem::path& spectrum_csv,
                const std::filesystem::path& png, const std::string& title, double speed_m_s);

// The modal analysis (hdisim modes): the air film's stiffness and damping against
// frequency (film_coefficients.csv) and the modes' frequencies, damping ratios and
// shapes (modes.json).
bool plot_modes(const std::filesystem::path& film_csv, const std::filesystem::path& modes_json,
                const std::filesystem::path& png);

// The tools/ folder holding plot.py (source tree or installed share/hdisim).
std::filesystem::path tools_dir();

}  // namespace hdisim::io
