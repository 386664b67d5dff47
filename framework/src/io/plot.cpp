#include "hdisim/io/plot.hpp"

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <boost/dll/runtime_symbol_info.hpp>

#include "hdisim/io/process.hpp"

namespace hdisim::io {

namespace {

// Debian's matplotlib serves /usr/bin/python3 only (TOOLCHAIN.md); a python3 earlier
// on PATH may not see it.
constexpr const char* kPython = "/usr/bin/python3";

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Runs the script without a shell so that paths with spaces or quotes need no escaping.
bool run_plot(std::vector<std::string> args) {
  const auto script = tools_dir() / "plot.py";
  args.insert(args.begin(), {kPython, script.string()});
  int status = -1;
  try {
    status = Child(args).wait();
  } catch (const std::runtime_error&) {  // python3 cannot be started
  }
  if (status != 0) {
    std::cerr << "warning: plot not written (" << script.string() << " failed; is python3-matplotlib installed?)\n";
    return false;
  }
  return true;
}

}  // namespace

std::filesystem::path tools_dir() {
  const auto exe_dir = boost::dll::program_location().parent_path();
  const std::filesystem::path installed = std::filesystem::path(exe_dir.string()) / HDISIM_DATA_RELDIR / "tools";
  if (std::filesystem::exists(installed / "plot.py")) return installed;
  return HDISIM_SOURCE_TOOLS_DIR;
}

bool plot_field(const std::filesystem::path& csv, const std::string& column, const std::filesystem::path& png,
                const std::string& title, const std::string& label, double scale, bool log_colour,
                bool zoom_nonzero) {
  return plot_fields(csv, {{column, png, title}}, label, scale, log_colour, zoom_nonzero);
}

bool plot_fields(const std::filesystem::path& csv, const std::vector<FieldMap>& maps, const std::string& label,
                 double scale, bool log_colour, bool zoom_nonzero, bool diverging) {
  if (maps.empty()) return true;
  std::vector<std::string> args{"fields", csv.string(), "--label", label, "--scale", number(scale)};
  for (const auto& m : maps) args.insert(args.end(), {"--map", m.column, m.png.string(), m.title});
  if (log_colour) args.push_back("--log");
  if (zoom_nonzero) args.push_back("--zoom-nonzero");
  if (diverging) args.push_back("--diverging");
  return run_plot(args);
}

bool plot_lines(const std::filesystem::path& csv, const std::string& x, const std::vector<std::string>& ys,
                const std::filesystem::path& png, const std::string& title, bool logx) {
  std::vector<std::string> args{"lines", csv.string(), "--x", x, "--out", png.string(), "--title", title};
  for (const auto& y : ys) args.insert(args.end(), {"--y", y});
  if (logx) args.push_back("--logx");
  return run_plot(args);
}

bool plot_dynamics(const std::filesystem::path& history_csv, const std::filesystem::path& spectra_csv,
                   const std::filesystem::path& png, const std::string& title) {
  return run_plot({"dynamics", history_csv.string(), spectra_csv.string(), "--out", png.string(), "--title", title});
}

bool plot_inplane(const std::filesystem::path& history_csv, const std::filesystem::path& spectra_csv,
                  const std::filesystem::path& png, const std::string& title) {
  return run_plot({"inplane", history_csv.string(), spectra_csv.string(), "--out", png.string(), "--title", title});
}

bool plot_overlay(const std::vector<PlotRun>& runs, const std::vector<std::string>& signals,
                  const std::filesystem::path& png, const std::string& title, bool spectra) {
  std::vector<std::string> args{"overlay"};
  for (const auto& r : runs) args.insert(args.end(), {"--run", r.label, r.dir.string()});
  for (const auto& s : signals) args.insert(args.end(), {"--signal", s});
  args.insert(args.end(), {"--out", png.string(), "--title", title});
  if (!spectra) args.push_back("--no-spectra");
  return run_plot(args);
}

bool plot_track(const std::filesystem::path& track_csv, const std::filesystem::path& spectrum_csv,
                const std::filesystem::path& png, const std::string& title, double speed_m_s) {
  return run_plot({"track", track_csv.string(), spectrum_csv.string(), "--out", png.string(), "--title", title,
                   "--speed-m-s", number(speed_m_s)});
}

bool plot_modes(const std::filesystem::path& film_csv, const std::filesystem::path& modes_json,
                const std::filesystem::path& png) {
  return run_plot({"modes", film_csv.string(), modes_json.string(), "--out", png.string()});
}

}  // namespace hdisim::io
