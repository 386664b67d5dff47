#include "hdisim/config/section_validator.hpp"

#include <algorithm>

#include "hdisim/plugin/suggest.hpp"
#include "hdisim/config/toml_values.hpp"

namespace hdisim::config_detail {

std::vector<std::pair<std::string, const toml::node*>> in_source_order(const toml::table& table) {
  struct Entry {
    std::string key;
    const toml::node* node;
    toml::source_position at;
  };
  std::vector<Entry> entries;
  for (const auto& [k, v] : table) entries.push_back({std::string(k.str()), &v, k.source().begin});
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const bool a_pos = a.at.line > 0, b_pos = b.at.line > 0;
    if (a_pos != b_pos) return a_pos;
    return std::tie(a.at.line, a.at.column) < std::tie(b.at.line, b.at.column);
  });
  std::vector<std::pair<std::string, const toml::node*>> out;
  for (const auto& e : entries) out.emplace_back(e.key, e.node);
  return out;
}

toml::source_region key_region(const toml::table& table, const std::string& name) {
  for (const auto& [k, v] : table)
    if (k.str() == name) return k.source();
  return {};
}

namespace {

ParamValue checked_value(const std::string& name, const std::string& key, const toml::node& node,
                         const ParamSpec& spec, const Diagnostics& diag) {
  const std::string dotted = name + "." + key;
  auto value = to_param_value(node, spec.type);
  if (!value)
    diag.fail(dotted, node.source(),
              "[" + name + "] " + key + ": expected " + with_article(spec.type) + ", got " + describe(node));
  if (auto problem = spec.check(*value); !problem.empty()) {
    std::string hint;
    if (const auto* s = std::get_if<std::string>(&*value); s && !spec.choices.empty())
      hint = did_you_mean(*s, spec.choices);
    diag.fail(dotted, node.source(), "[" + name + "] " + key + ": expected " + problem + hint);
  }
  return std::move(*value);
}

}  // namespace

Params validate_section(const SectionRef& section, const ParamList& declared, const Diagnostics& diag,
                        std::map<std::string, ValueOrigin>* origins) {
  return validate_sections({section}, declared, diag, origins);
}

Params validate_sections(const std::vector<SectionRef>& parts, const ParamList& declared, const Diagnostics& diag,
                         std::map<std::string, ValueOrigin>* origins) {
  Params out;
  struct Given {
    std::string dotted;
    ValueOrigin at;
  };
  std::map<std::string, Given> given_in;  // by key: where an earlier table gave it
  for (const SectionRef& section : parts) {
    if (!section.table) continue;
    const std::string& name = section.name;
    for (const auto& [key, node] : in_source_order(*section.table)) {
      if (section.extra_keys.count(key) || (section.owns && !section.owns(key))) continue;
      const std::string dotted = name + "." + key;
      const ParamSpec* spec = declared.find(key);
      if (!spec) {
        std::vector<std::string> valid(section.extra_keys.begin(), section.extra_keys.end());
        for (const auto& s : declared.specs()) valid.push_back(s.name);
        std::sort(valid.begin(), valid.end());
        diag.fail(dotted, key_region(*section.table, key),
                  "[" + name + "] unknown key '" + key + "'" +
                      did_you_mean_then(key, valid, valid.empty() ? "it has no parameters" : "valid keys: " + join(valid)));
      }
      ParamValue value = checked_value(name, key, *node, *spec, diag);
      if (auto earlier = given_in.find(key); earlier != given_in.end() && !diag.from_override(dotted)) {
        if (diag.from_override(earlier->second.dotted)) continue;  // the override's value stands
        diag.fail(dotted, key_region(*section.table, key),
                  "[" + name + "] " + key + " is given twice, also as " + earlier->second.dotted + " at " +
                      earlier->second.at.text + "; keep one");
      }
      const ValueOrigin at = diag.origin(dotted, node->source());
      given_in[key] = {dotted, at};
      out.set(key, std::move(value));
      if (origins) (*origins)[dotted] = at;
    }
  }
  // A missing key is reported at the last table given (a model's own sub-table before
  // the flat keys beside `model`).
  const SectionRef* at = parts.empty() ? nullptr : &parts.front();
  for (const SectionRef& s : parts)
    if (s.table) at = &s;
  for (const auto& spec : declared.specs()) {
    if (out.has(spec.name)) continue;
    if (spec.required()) {
      const std::string name = at ? at->name : std::string();
      const std::string what = "[" + name + "] missing required key '" + spec.name + "' (" +
                               with_article(spec.type) + (spec.unit != "1" ? " in " + spec.unit : "") + ": " +
                               spec.doc + ")";
      if (at && at->table) diag.fail(name, at->table->source(), what);
      diag.fail_at_line(name, 0, 0, what);
    }
    out.set(spec.name, *spec.default_value);
  }
  return out;
}

}  // namespace hdisim::config_detail
