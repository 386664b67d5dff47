#include "hdisim/inspect/plugin_list.hpp"

#include "hdisim/config/loader.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim {

namespace {

void print_param(std::ostream& out, const ParamSpec& p) {
  out << "    " << p.name << " (" << to_string(p.type) << ", " << p.unit << ") "
      << (p.required() ? std::string("required") : "default " + value_text(*p.default_value));
  if (auto r = p.range_text(); !r.empty()) out << ", " << r;
  out << ": " << p.doc << "\n";
}

}  // namespace

void print_plugins(const PluginRegistry& registry, const std::optional<std::string>& kind, std::ostream& out) {
  std::size_t shown = 0;
  for (const auto& r : registry.all()) {
    if (kind && r.kind != *kind) continue;
    if (shown++) out << "\n";
    out << r.kind << " " << r.name << " " << r.version << "\n"
        << "  " << r.description << "\n"
        << "  library: " << r.library.string() << "\n";
    if (r.params.specs().empty()) {
      out << "  parameters: none\n";
      continue;
    }
    out << "  parameters:\n";
    for (const auto& p : r.params.specs()) print_param(out, p);
  }
  if (!shown) {
    std::vector<std::string> dirs;
    for (const auto& d : registry.search_path()) dirs.push_back(d.string());
    out << "no " << (kind ? *kind + " " : std::string()) << "plugins found (searched: " << join(dirs) << ")\n";
  }
}

RunConfig plugin_config(const std::string& kind, const std::string& model, const std::vector<std::string>& sets,
                        PluginRegistry& registry) {
  if (!registry.find(kind, model)) {
    const auto valid = registry.names(kind);
    throw PluginError("unknown " + kind + " model '" + model + "'" +
                      did_you_mean_then(model, valid, "valid " + kind + " models: " + join(valid)));
  }
  std::vector<std::string> overrides;
  for (const auto& s : sets) overrides.push_back(s.find('.') < s.find('=') ? s : kind + "." + s);
  return load_config_text(run_schema(), "[" + kind + "]\nmodel = \"" + model + "\"\n", "inspect", overrides, registry);
}

}  // namespace hdisim
