#include "hdisim/config/loader.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "hdisim/config/diagnostics.hpp"
#include "hdisim/core/text_file.hpp"
#include "hdisim/config/schema.hpp"
#include "hdisim/plugin/kinds.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/config/overrides.hpp"
#include "hdisim/config/section_validator.hpp"
#include "hdisim/config/toml_values.hpp"

namespace hdisim {

using namespace config_detail;
namespace fs = std::filesystem;

namespace {

struct Loader {
  const ConfigSchema& schema;
  const Diagnostics& diag;
  const toml::table& root;
  fs::path base_dir;  // relative paths in the config are read from here
  PluginRegistry& registry;
  std::map<std::string, std::string> file_models;  // by kind: the model the file names, before overrides
  RunConfig out;

  void check_known_table(const std::string& name, const toml::node& node) {
    const bool known = schema.find(name) || find_plugin_section(name) || name == kPluginsSection;
    if (!known) {
      const auto valid = schema.section_names();
      diag.fail(name, key_region(root, name),
                "unknown section [" + name + "]" +
                    did_you_mean_then(name, valid, "valid sections: " + join(valid), "[", "]"));
    }
    if (!node.is_table()) diag.fail(name, node.source(), "[" + name + "] must be a table, got " + describe(node));
  }

  void load_search_path() {
    const toml::table* t = root[kPluginsSection].as_table();
    if (!t) return;
    for (const auto& [key, node] : in_source_order(*t)) {
      const std::string dotted = std::string(kPluginsSection) + "." + key;
      if (key != kSearchPathKey)
        diag.fail(dotted, key_region(*t, key),
                  "[plugins] unknown key '" + key + "'" + did_you_mean_then(key, {kSearchPathKey}, std::string("valid keys: ") + kSearchPathKey));
      const toml::array* dirs = node->as_array();
      const bool all_strings = dirs && dirs->is_homogeneous(toml::node_type::string);
      if (!dirs || (!dirs->empty() && !all_strings))
        diag.fail(dotted, node->source(),
                  "[plugins] search_path: expected an array of strings (folders), got " + describe(*node));
      for (const auto& entry : *dirs) {
        const fs::path dir = (base_dir / entry.as_string()->get()).lexically_normal();
        try {
          registry.scan(dir);
        } catch (const PluginError& e) {
          diag.fail(dotted, entry.source(), std::string("[plugins] search_path: ") + e.what());
        }
        out.plugin_search_path.push_back(dir);
      }
    }
  }

  // File-path parameters (ParamList::Builder::file_path()) reach their consumer
  // absolute: a plugin gets only its Params, never the config's folder.
  Params with_absolute_paths(Params p, const ParamList& declared) const {
    for (const auto& spec : declared.specs()) {
      if (spec.type != ParamType::String || spec.unit != kFilePathUnit) continue;
      const fs::path value(p.string(spec.name));
      if (!value.empty() && value.is_relative()) p.set(spec.name, (base_dir / value).lexically_normal().string());
    }
    return p;
  }

  void load_framework_section(const FrameworkSection& s) {
    const ParamList declared = s.params();
    out.sections[s.name] =
        with_absolute_paths(validate_section({s.name, root[s.name].as_table(), {}, {}}, declared, diag, &out.origins), declared);
  }

  std::string unknown_model_message(const PluginSection& s, const PluginKind& k, const std::string& model,
                                    bool optional_physics) {
    auto valid = registry.names(s.kind);
    std::string msg = "[" + s.kind + "] unknown " + k.noun + " '" + model + "'" + did_you_mean_then(model, valid, "valid " + std::string(k.noun) + "s: " + join(valid));
    if (optional_physics) msg += " (or \"none\")";
    if (valid.empty()) {
      std::vector<std::string> dirs;
      for (const auto& d : registry.search_path()) dirs.push_back(d.string());
      msg += "; plugin folders searched: " + join(dirs);
    }
    return msg;
  }

  // A plugin section holds `model`, the flat keys (parameters of the model the file
  // names, or of the one in use when it names none; a flat key written by an override
  // is the model in use's) and one sub-table of parameters per model.
  void load_plugin_section(const PluginSection& s) {
    const toml::table* t = root[s.kind].as_table();
    const PluginKind& k = *find_plugin_kind(s.kind);
    const bool optional_physics = !s.default_model.has_value();
    const std::string dotted = s.kind + "." + kModelKey;
    std::vector<std::string> flat;
    std::vector<std::string> model_tables;
    if (t)
      for (const auto& [key, node] : in_source_order(*t)) {
        if (key == kModelKey) continue;
        (node->is_table() ? model_tables : flat).push_back(key);
      }
    const toml::node* model_node = t ? t->get(kModelKey) : nullptr;
    std::string model;
    bool off = false;
    if (!model_node && flat.empty()) {
      // No section, or only models' parameters: the default when present (an
      // installation without the default plugin can still check configs for the
      // physics it has), else the physics is off.
      off = !(s.default_model && registry.find(s.kind, *s.default_model));
      model = off ? kModelNone : *s.default_model;
    } else if (!model_node) {
      if (!s.default_model)
        diag.fail(s.kind, t->source(),
                  "[" + s.kind + "] missing required key 'model'; valid " + k.noun + "s: " +
                      join(registry.names(s.kind)) + " (or \"none\")");
      model = *s.default_model;
    } else if (auto str = model_node->as_string()) {
      model = str->get();
      // Where the choice was written: a check that blames the model (a disk profile
      // that puts the start into the disk) names that line or --set.
      out.origins[dotted] = diag.origin(dotted, model_node->source());
    } else {
      diag.fail(dotted, model_node->source(),
                "[" + s.kind + "] model: expected a string naming a " + k.noun + ", got " + describe(*model_node));
    }
    const auto named = file_models.find(s.kind);
    const std::string file_model = named != file_models.end() ? named->second : model;
    auto owner = [&](const std::string& key) {
      return diag.from_override(s.kind + "." + key) ? model : file_model;
    };

    off = off || (optional_physics && model == kModelNone);
    if (off) {
      for (const auto& key : flat)
        if (owner(key) == kModelNone)
          diag.fail(s.kind + "." + key, key_region(*t, key),
                    "[" + s.kind + "] key '" + key + "' has no effect with model = \"none\"; remove it or choose a " +
                        k.noun);
    } else {
      if (!registry.find(s.kind, model)) {
        const auto where = model_node ? model_node->source() : t->source();
        diag.fail(model_node ? dotted : s.kind, where, unknown_model_message(s, k, model, optional_physics));
      }
      for (const auto& key : flat)
        if (owner(key) == model) refuse_other_models_key(s, *t, key, model);
      choose(s, model, model_parts(s, t, model, owner, flat));
    }
    // The other models' parameters: checked, but only a warning (they are not used).
    std::set<std::string> others(model_tables.begin(), model_tables.end());
    for (const auto& key : flat)
      if (owner(key) != model) others.insert(owner(key));
    others.erase(model);
    for (const auto& other : others) check_unused_model(s, k, t, other, model, owner, flat);
  }

  // The tables holding `model`'s parameters: its flat keys, then its sub-table.
  template <class Owner>
  std::vector<SectionRef> model_parts(const PluginSection& s, const toml::table* t, const std::string& model,
                                      const Owner& owner, const std::vector<std::string>& flat) const {
    std::set<std::string> own;
    for (const auto& key : flat)
      if (owner(key) == model) own.insert(key);
    std::vector<SectionRef> parts;
    parts.push_back({s.kind, t, {kModelKey}, [own](const std::string& key) { return own.count(key) != 0; }});
    const toml::table* sub = t ? (*t)[model].as_table() : nullptr;
    parts.push_back({s.kind + "." + model, sub, {}, {}});
    return parts;
  }

  // A flat key that `model` does not declare but another model of the kind does: the
  // usual unknown-key message would not say where it belongs.
  void refuse_other_models_key(const PluginSection& s, const toml::table& t, const std::string& key,
                               const std::string& model) const {
    if (registry.find(s.kind, model)->params.find(key)) return;
    std::vector<std::string> declaring;
    for (const auto& name : registry.names(s.kind))
      if (registry.find(s.kind, name)->params.find(key)) declaring.push_back(name);
    if (declaring.empty()) return;  // the usual message, with its did-you-mean
    std::vector<std::string> valid{kModelKey};
    for (const auto& spec : registry.find(s.kind, model)->params.specs()) valid.push_back(spec.name);
    std::sort(valid.begin(), valid.end());
    diag.fail(s.kind + "." + key, key_region(t, key),
              "[" + s.kind + "] unknown key '" + key + "' for model \"" + model + "\"; valid keys: " + join(valid) +
                  "; '" + key + "' is a parameter of " + join(declaring, " and ") + ": give it in [" + s.kind + "." +
                  declaring.front() + "] to keep it for that model");
  }

  template <class Owner>
  void check_unused_model(const PluginSection& s, const PluginKind& k, const toml::table* t, const std::string& other,
                          const std::string& model, const Owner& owner, const std::vector<std::string>& flat) {
    const std::string unused = " (not used: the " + std::string(k.noun) + " is \"" + model + "\")";
    const PluginRecord* r = registry.find(s.kind, other);
    try {
      if (!r) {
        const toml::node* sub = t->get(other);
        const auto where = sub ? key_region(*t, other) : toml::source_region{};
        const auto valid = registry.names(s.kind);
        diag.fail(s.kind + "." + other, where,
                  "[" + s.kind + "." + other + "] no " + k.noun + " '" + other + "' is loaded, so its parameters are not "
                  "checked" + did_you_mean_then(other, valid, "valid " + std::string(k.noun) + "s: " + join(valid)));
      }
      validate_sections(model_parts(s, t, other, owner, flat), r->params, diag, nullptr);
    } catch (const ConfigError& e) {
      std::string text = e.what();
      const std::string tag = ": error: ";
      if (auto at = text.find(tag); at != std::string::npos) text.replace(at, tag.size(), ": warning: ");
      out.warnings.push_back(text + unused);
    }
  }

  void choose(const PluginSection& s, const std::string& model, const std::vector<SectionRef>& parts) {
    const PluginRecord* r = registry.find(s.kind, model);
    Params p = with_absolute_paths(validate_sections(parts, r->params, diag, &out.origins), r->params);
    // Code names a parameter by KIND.KEY wherever it was written.
    for (const auto& spec : r->params.specs())
      if (auto it = out.origins.find(s.kind + "." + model + "." + spec.name); it != out.origins.end())
        out.origins[s.kind + "." + spec.name] = it->second;
    out.plugins[s.kind] = PluginChoice{s.kind, model, std::move(p)};
  }

  RunConfig run() {
    // [plugins] first: the plugin sections are checked against what it loads.
    if (const toml::node* p = root.get(kPluginsSection)) {
      check_known_table(kPluginsSection, *p);
      load_search_path();
    }
    // Then the sections in the order they appear, so the first error reported is the
    // first in the file; absent ones last (their defaults can only fail on required keys).
    for (const auto& [name, node] : in_source_order(root)) {
      check_known_table(name, *node);
      load_section(name);
    }
    for (const auto& s : schema.sections) load_section(s.name);
    for (const auto& s : plugin_sections()) load_section(s.kind);
    return std::move(out);
  }

  void load_section(const std::string& name) {
    if (!done.insert(name).second) return;
    if (auto f = schema.find(name)) load_framework_section(*f);
    else if (auto p = find_plugin_section(name)) load_plugin_section(*p);
  }

  std::set<std::string> done;
};

// By kind, the model each plugin section of the file names (its flat keys are that model's).
std::map<std::string, std::string> file_models(const toml::table& root) {
  std::map<std::string, std::string> named;
  for (const auto& s : plugin_sections())
    if (const toml::table* t = root[s.kind].as_table())
      if (const auto* model = t->get_as<std::string>(kModelKey)) named[s.kind] = model->get();
  return named;
}

RunConfig load(const ConfigSchema& schema, std::string_view text, const std::string& source_name, const fs::path& file,
               const std::vector<std::string>& overrides, PluginRegistry& registry,
               const std::vector<OverrideOrigin>& origins) {
  toml::table root = parse_toml(text, source_name);
  Diagnostics diag(source_name);
  const auto named = file_models(root);
  apply_overrides(root, overrides, diag, origins);
  const fs::path base = file.empty() ? fs::current_path() : fs::absolute(file).parent_path();
  Loader loader{schema, diag, root, base, registry, named, {}, {}};
  RunConfig config = loader.run();
  config.path = file;
  config.source = source_name;
  return config;
}

}  // namespace

void fail_at(const RunConfig& config, const std::string& dotted, const std::string& message) {
  const ValueOrigin o = config.origin(dotted);
  throw ConfigError(o.text + ": error: " + message, config.source, o.line, o.column, dotted);
}

RunConfig load_config(const ConfigSchema& schema, const fs::path& file, const std::vector<std::string>& overrides,
                      PluginRegistry& registry, const std::vector<OverrideOrigin>& origins) {
  const TextFile text = read_text_file(file);
  if (!text.ok())
    throw ConfigError(file.string() + ": error: cannot read the config file: " + text.error, file.string(), 0, 0, "");
  return load(schema, text.text, file.string(), file, overrides, registry, origins);
}

RunConfig load_config_text(const ConfigSchema& schema, std::string_view toml, const std::string& source_name,
                           const std::vector<std::string>& overrides, PluginRegistry& registry) {
  return load(schema, toml, source_name, {}, overrides, registry, {});
}

std::optional<std::string> unchecked_string(const fs::path& file, const std::vector<std::string>& overrides,
                                            const std::string& dotted) {
  const TextFile text = read_text_file(file);
  if (!text.ok()) return std::nullopt;
  try {
    toml::table root = parse_toml(text.text, file.string());
    Diagnostics diag(file.string());
    for (const auto& o : overrides) try {
        apply_overrides(root, {o}, diag);
      } catch (const ConfigError&) {  // a malformed override says nothing about this key
      }
    if (auto v = root.at_path(dotted).value<std::string>()) return *v;
  } catch (const ConfigError&) {  // malformed TOML
  }
  return std::nullopt;
}

}  // namespace hdisim
