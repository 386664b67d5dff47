#include "hdisim/config/overrides.hpp"

#include <algorithm>

#include "hdisim/config/loader.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/text.hpp"
#include "hdisim/config/toml_values.hpp"

namespace hdisim::config_detail {

namespace {

[[noreturn]] void bad_override(const std::string& text, const OverrideOrigin& origin, const std::string& why) {
  if (origin.file.empty()) throw ConfigError("--set " + text + ": error: " + why, "", 0, 0, "");
  throw ConfigError(origin.file + ":" + std::to_string(origin.line) + ":" + std::to_string(origin.column) +
                        ": error: " + why,
                    origin.file, origin.line, origin.column, "");
}

// Blanks around a --set key and value: spaces and tabs only.
std::string trim(const std::string& s) { return text::trim(s, " \t"); }

toml::table parse_value(const std::string& text, const OverrideOrigin& origin, const std::string& value) {
  try {
    const std::string doc = "v = " + value;
    toml::table t = toml::parse(std::string_view(doc), std::string_view("--set"));
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error& e) {
    const bool meant_as_toml = !value.empty() && std::string("\"'[{").find(value.front()) != std::string::npos;
    if (meant_as_toml) bad_override(text, origin, "malformed TOML value '" + value + "': " + std::string(e.description()));
  }
  toml::table t;
  t.insert("v", value);
  return t;
}

// The table `name` of `parent` (created when absent, recorded as written by the override).
toml::table* sub_table(toml::table& parent, const std::string& name, const std::string& text,
                       const OverrideOrigin& origin, Diagnostics& diag, const std::string& prefix = "") {
  toml::node* existing = parent.get(name);
  if (!existing) {
    parent.insert(name, toml::table{});
    diag.set_override(prefix + name, text, origin);
    existing = parent.get(name);
  }
  toml::table* table = existing->as_table();
  if (!table)
    bad_override(text, origin, "[" + prefix + name + "] is not a table in the config (it is " + describe(*existing) + ")");
  return table;
}

}  // namespace

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, Diagnostics& diag,
                     const std::vector<OverrideOrigin>& origins) {
  for (std::size_t n = 0; n < overrides.size(); ++n) {
    const std::string& text = overrides[n];
    const OverrideOrigin origin = n < origins.size() ? origins[n] : OverrideOrigin{};
    const auto eq = text.find('=');
    const std::string forms = "expected SECTION.KEY=VALUE (or KIND.MODEL.KEY=VALUE for a parameter of one model of a "
                              "plugin section)";
    if (eq == std::string::npos || text.find('.') > eq) bad_override(text, origin, forms);
    const std::string dotted = trim(text.substr(0, eq));
    const auto path = parse_config_key(dotted);
    if (!path) {
      std::string why = forms + ", got '" + dotted + "'";
      const auto first = dotted.find('.'), second = dotted.find('.', first + 1);
      const bool three_parts = std::count(dotted.begin(), dotted.end(), '.') == 2 && first > 0 &&
                               second > first + 1 && second + 1 < dotted.size();
      if (three_parts && !find_plugin_section(dotted.substr(0, first))) {
        std::vector<std::string> kinds;
        for (const auto& p : plugin_sections()) kinds.push_back(p.kind);
        why += "; [" + dotted.substr(0, dotted.find('.')) + "] is not a plugin section (" + join(kinds) + ")";
      }
      bad_override(text, origin, why);
    }
    toml::table* table = sub_table(root, path->section, text, origin, diag);
    if (!path->model.empty()) table = sub_table(*table, path->model, text, origin, diag, path->section + ".");
    toml::table value = parse_value(text, origin, trim(text.substr(eq + 1)));
    value.get("v")->visit([&](auto& node) { table->insert_or_assign(path->key, std::move(node)); });
    diag.set_override(dotted, text, origin);
  }
}

}  // namespace hdisim::config_detail
