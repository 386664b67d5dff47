#include "hdisim/assembly/equilibrium_hint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hdisim/assembly/slider_case.hpp"
#include "hdisim/core/air.hpp"
#include "hdisim/core/disk_velocity.hpp"

namespace hdisim {

namespace {

double norm(const std::array<double, 3>& e) { return std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]); }

std::string num4g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Candidate {
  std::string dotted;    // "disk.skew_deg"
  std::string section;   // "disk" or the plugin kind
  std::string key;
  std::string unit;
  double value = 0, default_value = 0;
  double imbalance = 0;  // with the default, at the same attitude
};

// The real parameters among `keys` the config wrote with a value other than the default.
void add_written(const RunConfig& config, const std::string& section, const ParamList& declared, const Params& values,
                 const std::vector<std::string>& keys, std::vector<Candidate>& out) {
  for (const std::string& key : keys) {
    const ParamSpec* spec = declared.find(key);
    if (!spec || spec->type != ParamType::Real || !spec->default_value || !config.origins.count(section + "." + key))
      continue;
    const double v = values.real(key), d = std::get<double>(*spec->default_value);
    if (v != d) out.push_back({section + "." + key, section, key, spec->unit, v, d, 0});
  }
}

}  // namespace

std::string equilibrium_hint(const RunConfig& config, const PluginRegistry& registry, const Attitude& at,
                             const std::array<double, 3>& scaled_errors, const SteadyOptions& options) {
  std::vector<Candidate> candidates;
  for (const auto& [name, declared] : {std::pair<const char*, ParamList>{"disk", disk_params()},
                                       std::pair<const char*, ParamList>{"air", AirProperties::params()}}) {
    std::vector<std::string> keys;
    for (const auto& spec : declared.specs()) keys.push_back(spec.name);
    add_written(config, name, declared, config.section(name), keys, candidates);
  }
  if (const PluginChoice* susp = config.plugin("suspension"))
    if (const PluginRecord* rec = registry.find("suspension", susp->name))
      add_written(config, "suspension", rec->params, susp->params,
                  {"preload_N", "pitch_torque_N_m", "roll_torque_N_m", "load_x_offset_m", "load_y_offset_m",
                   "pitch_static_rad", "roll_static_rad"},
                  candidates);
  const double now = norm(scaled_errors);
  std::vector<Candidate> moved;
  for (Candidate& c : candidates) {
    RunConfig changed = config;
    if (changed.sections.count(c.section))
      changed.sections[c.section].set(c.key, c.default_value);
    else
      changed.plugins[c.section].params.set(c.key, c.default_value);
    try {
      SliderCase k = make_case(changed, registry);
      c.imbalance = norm(scaled_imbalance(steady_problem(k), at, options));
    } catch (const std::exception&) {
      continue;  // the default does not make a case that solves there: no figure to give
    }
    if (std::isfinite(c.imbalance) && std::fabs(c.imbalance - now) >= 0.1 * now) moved.push_back(c);
  }
  if (moved.empty()) return "";
  std::sort(moved.begin(), moved.end(), [&](const Candidate& a, const Candidate& b) {
    return std::fabs(a.imbalance - now) > std::fabs(b.imbalance - now);
  });
  if (moved.size() > 2) moved.resize(2);
  std::string hint = "; the inputs that most change the imbalance there (scaled " + num4g(now) + "): ";
  std::string culprits;
  int n_culprits = 0;
  for (std::size_t n = 0; n < moved.size(); ++n) {
    const Candidate& c = moved[n];
    const ValueOrigin o = config.origin(c.dotted);
    hint += (n ? ", " : "") + std::string("[") + c.section + "] " + c.key + " = " + num4g(c.value) + " " + c.unit +
            " (" + o.text + "; with its default " + num4g(c.default_value) + " " + c.unit + " it is " +
            num4g(c.imbalance) + ")";
    // Only an input whose default at least halves the imbalance is what moved the
    // slider out of balance; one whose default makes it worse only shows the slope.
    if (c.imbalance <= 0.5 * now) {
      culprits += (culprits.empty() ? "" : " and ") + ("[" + c.section + "] " + c.key);
      ++n_culprits;
    }
  }
  if (!culprits.empty()) hint += "; " + culprits + (n_culprits > 1 ? " move" : " moves") + " the slider out of the range where the ABS can balance the load";
  return hint;
}

}  // namespace hdisim
