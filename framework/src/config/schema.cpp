#include "hdisim/config/schema.hpp"

#include <algorithm>

#include "hdisim/core/air.hpp"
#include "hdisim/core/attitude.hpp"
#include "hdisim/core/disk_velocity.hpp"
#include "hdisim/core/dynamics_options.hpp"
#include "hdisim/core/modes_options.hpp"
#include "hdisim/core/slider.hpp"
#include "hdisim/geometry/grid_builder.hpp"
#include "hdisim/plugin.hpp"
#include "hdisim/plugin/kinds.hpp"
#include "hdisim/reynolds/bearing.hpp"
#include "hdisim/reynolds/shear_options.hpp"
#include "hdisim/steady/steady_solver.hpp"

namespace hdisim {

const std::vector<FrameworkSection>& framework_sections() {
  static const std::vector<FrameworkSection> sections = {
      {"air", "Ambient air: the reference state of the Reynolds equation.", &AirProperties::params},
      {"slider", "Slider body dimensions and the air-bearing surface (ABS) geometry file.", &SliderSpec::params},
      {"disk", "Disk motion under the slider.", &disk_params},
      {"grid", "Air-bearing grid: node counts and where nodes are clustered.", &GridSpec::params},
      {"solver", "Newton solver of the Reynolds equation.", &ReynoldsOptions::params},
      {"shear", "Air shear on the ABS: which mean free path its slip Couette term uses.", &ShearOptions::params},
      {"attitude", "Slider attitude: the fixed attitude of a pressure solve, the initial guess of a steady one.",
       &Attitude::params},
      {"steady", "Steady flying attitude search (force and moment balance with the suspension).",
       &SteadyOptions::params},
      {"dynamics", "Six-DOF time integration of `hdisim run`: step, Newmark parameters, initial state, output.",
       &DynamicsOptions::params},
      {"modes", "Modal analysis of `hdisim modes`: band, degrees of freedom, state linearised about.",
       &ModesOptions::params},
      {"output", "Where results go.", &OutputSpec::params},
  };
  return sections;
}

const std::vector<PluginSection>& plugin_sections() {
  static const std::vector<PluginSection> sections = [] {
    std::vector<PluginSection> v;
    for (const PluginKind& k : plugin_kinds())
      v.push_back({k.name, k.default_model ? std::optional<std::string>(k.default_model) : std::nullopt, k.doc});
    return v;
  }();
  return sections;
}

const FrameworkSection* find_framework_section(const std::string& name) {
  for (const auto& s : framework_sections())
    if (s.name == name) return &s;
  return nullptr;
}

const PluginSection* find_plugin_section(const std::string& name) {
  for (const auto& s : plugin_sections())
    if (s.kind == name) return &s;
  return nullptr;
}

std::vector<std::string> section_names() {
  std::vector<std::string> names{kPluginsSection};
  for (const auto& s : framework_sections()) names.push_back(s.name);
  for (const auto& s : plugin_sections()) names.push_back(s.kind);
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<ConfigKeyPath> parse_config_key(std::string_view dotted) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto dot = dotted.find('.', start);
    parts.emplace_back(dotted.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (parts.back().empty()) return std::nullopt;
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  if (parts.size() == 2) return ConfigKeyPath{parts[0], "", parts[1]};
  if (parts.size() == 3 && find_plugin_section(parts[0])) return ConfigKeyPath{parts[0], parts[1], parts[2]};
  return std::nullopt;
}

}  // namespace hdisim
