#include "hdisim/plugin/kinds.hpp"

#include <algorithm>

#include "hdisim/plugin.hpp"
#include "hdisim/plugin_kinds.hpp"

namespace hdisim {

const std::vector<PluginKind>& plugin_kinds() {
  static const std::vector<PluginKind> table = {
#define HDISIM_KIND_ROW(name, Interface, noun, default_model, doc) \
  {kind::name, &typeid(Interface), "hdisim::" #Interface, noun, default_model, doc},
      HDISIM_PLUGIN_KINDS(HDISIM_KIND_ROW)
#undef HDISIM_KIND_ROW
  };
  return table;
}

const PluginKind* find_plugin_kind(std::string_view name) {
  for (const auto& k : plugin_kinds())
    if (name == k.name) return &k;
  return nullptr;
}

std::vector<std::string> plugin_kind_names() {
  std::vector<std::string> names;
  for (const auto& k : plugin_kinds()) names.emplace_back(k.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hdisim
