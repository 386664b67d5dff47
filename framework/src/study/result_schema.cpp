#include "hdisim/study/result_schema.hpp"

#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>

#include "hdisim/dynamics/history.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/study/study.hpp"

namespace hdisim::study {

namespace {

// The surface physics' entries of a pressure or steady result (results/case_output.cpp).
const std::vector<std::string> kSurface = {
    "contact_model", "contact_load_N", "contact_area_m2", "max_contact_pressure_Pa", "contact_solver.converged",
    "contact_solver.iterations", "contact_solver.residual", "adhesion_model", "adhesion_load_N", "adhesion_area_m2",
    "friction_law", "friction_N[n]", "friction_yaw_moment_N_m"};

std::vector<std::string> with_surface(std::vector<std::string> paths) {
  paths.insert(paths.end(), kSurface.begin(), kSurface.end());
  return paths;
}

// One step of a path: a name, or "[n]" (a list entry).
std::vector<std::string> steps(const std::string& path) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < path.size()) {
    if (path[at] == '.') ++at;
    if (path[at] == '[') {
      const std::size_t end = path.find(']', at);
      out.push_back("[n]");
      at = end + 1;
      continue;
    }
    std::size_t end = at;
    while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
    out.push_back(path.substr(at, end - at));
    at = end;
  }
  return out;
}

struct Node {
  std::map<std::string, std::unique_ptr<Node>> keys;  // "[n]": the entries of a list
  bool leaf = false;
};

std::unique_ptr<Node> tree(const std::vector<std::string>& paths) {
  auto root = std::make_unique<Node>();
  for (const std::string& path : paths)
    for (const std::string& signal : path.find("<signal>") == std::string::npos ? std::vector<std::string>{""}
                                                                                 : history_signals()) {
      Node* n = root.get();
      for (std::string s : steps(path)) {
        if (s == "<signal>") s = signal;
        auto& child = n->keys[s];
        if (!child) child = std::make_unique<Node>();
        n = child.get();
      }
      n->leaf = true;
    }
  return root;
}

std::string names(const Node& n) {
  std::vector<std::string> k;
  for (const auto& [name, child] : n.keys)
    if (name != "[n]") k.push_back(name);
  return join(k);
}

}  // namespace

const std::vector<std::string>& result_schema(const std::string& command) {
  // results/steady_results.cpp, pressure_results.cpp and run_results.cpp write these.
  static const std::vector<std::string> steady = with_surface(
      {"converged", "fh_tec_m", "fh_min_m", "fh_min_location_m[n]", "fh_transducer_m", "transducer_m[n]", "pitch_rad",
       "roll_rad", "air_load_N", "preload_N", "center_of_pressure_m[n]", "shear_force_N[n]", "shear_yaw_moment_N_m",
       "air_bearing_stiffness.rows", "air_bearing_stiffness.columns", "air_bearing_stiffness.K[n][n]",
       "surface_stiffness[n][n]", "iterations", "reynolds_iterations", "wall_s", "slip_model", "grid[n]", "fields",
       "warnings[n]"});
  static const std::vector<std::string> pressure = with_surface(
      {"load_N", "center_of_pressure_m[n]", "fh_min_m", "fh_min_location_m[n]", "shear_force_N[n]",
       "shear_yaw_moment_N_m", "fh_transducer_m", "iterations", "residual", "converged", "wall_s", "attitude.fh_m",
       "attitude.pitch_rad", "attitude.roll_rad", "slip_model", "grid[n]", "fields", "warnings[n]"});
  static const std::vector<std::string> run = {
      "completed", "interrupted", "resume", "t_s", "settings.t_end_s", "settings.dt_s", "settings.integrator",
      "settings.newmark_beta", "settings.newmark_gamma", "settings.spectral_radius", "settings.film_scheme",
      "settings.step_error_tolerance_m", "settings.force_tolerance", "settings.start", "settings.start_in_plane",
      "settings.start_fh_offset_m", "settings.output_every", "settings.slip_model", "settings.contact_model",
      "settings.adhesion_model", "settings.friction_law", "settings.disk_profile", "settings.grid[n]", "settings.rpm",
      "settings.radius_m", "settings.skew_deg", "settings.mass_kg", "initial_attitude.fh_m",
      "initial_attitude.pitch_rad", "initial_attitude.roll_rad", "steady_attitude.fh_m", "steady_attitude.pitch_rad",
      "steady_attitude.roll_rad", "steps", "steps_cut", "steps_refined", "substeps", "coupling_iterations",
      "reynolds_iterations", "wall_s", "wall_per_step_s", "history", "spectra", "signals.<signal>.mean",
      "signals.<signal>.rms", "signals.<signal>.peak_to_peak", "signals.<signal>.first_tenth_peak_to_peak",
      "signals.<signal>.last_tenth_peak_to_peak", "signals.<signal>.min", "signals.<signal>.max",
      "signals.<signal>.peaks[n].f_Hz", "signals.<signal>.peaks[n].amplitude", "resumed_at_s", "warnings[n]"};
  if (command == "steady") return steady;
  if (command == "pressure") return pressure;
  if (command == "run") return run;
  throw std::invalid_argument("no result schema for the command '" + command + "'");
}

std::string metric_schema_problem(const std::string& command, const std::string& path) {
  const std::string file = result_file(command);
  const auto root = tree(result_schema(command));
  const Node* n = root.get();
  std::string walked;
  for (const std::string& s : steps(path)) {
    const auto it = n->keys.find(s);
    if (it == n->keys.end()) {
      if (s == "[n]")
        return file + " has no '" + path + "': '" + walked + "' is " + (n->leaf ? "a value" : "an object") +
               ", not a list";
      std::vector<std::string> candidates;
      for (const auto& [name, child] : n->keys)
        if (name != "[n]") candidates.push_back(name);
      return file + " has no '" + path + "' (" + (walked.empty() ? "the file" : "'" + walked + "'") +
             " has no key '" + s + "'" + did_you_mean(s, candidates) + " keys: " + names(*n) + ")";
    }
    walked += s == "[n]" ? "[]" : (walked.empty() ? "" : ".") + s;
    n = it->second.get();
  }
  if (!n->leaf)
    return file + ": '" + path + "' is " + (n->keys.count("[n]") ? "a list" : "an object (keys: " + names(*n) + ")") +
           ", not a value: name one of its entries";
  return "";
}

}  // namespace hdisim::study
