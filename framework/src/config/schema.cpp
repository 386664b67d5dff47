#include "hdisim/config/schema.hpp"

#include <algorithm>

#include "hdisim/plugin/kinds.hpp"

namespace hdisim {

const std::vector<PluginSection>& plugin_sections() {
  static const std::vector<PluginSection> sections = [] {
    std::vector<PluginSection> v;
    for (const PluginKind& k : plugin_kinds())
      v.push_back({k.name, k.default_model ? std::optional<std::string>(k.default_model) : std::nullopt, k.doc});
    return v;
  }();
  return sections;
}

const FrameworkSection* ConfigSchema::find(const std::string& name) const {
  for (const auto& s : sections)
    if (s.name == name) return &s;
  return nullptr;
}

const PluginSection* find_plugin_section(const std::string& name) {
  for (const auto& s : plugin_sections())
    if (s.kind == name) return &s;
  return nullptr;
}

std::vector<std::string> ConfigSchema::section_names() const {
  std::vector<std::string> names{kPluginsSection};
  for (const auto& s : sections) names.push_back(s.name);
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
