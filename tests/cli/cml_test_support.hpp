// Helpers for the tests of `import cml` / `export cml` (tests/cli, tests/validation).
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "hdisim/config/loader.hpp"
#include "hdisim/cml/cml_import.hpp"
#include "hdisim/geometry/cml_run.hpp"
#include "hdisim/plugin/registry.hpp"
#include "hdisim/sections/run_schema.hpp"

namespace hdisim::test {

// The RunConfig of an import, also where this build lacks a plugin the import chose
// (the contact, adhesion and friction plugins are written in parallel): those
// sections are taken from the text as they are, their numbers as reals.
inline RunConfig imported_config(const CmlImport& imp, const std::filesystem::path& config_path, PluginRegistry& reg) {
  std::vector<std::string> missing;
  for (const auto& [kind, model] : imp.plugins)
    if (!reg.find(kind, model)) missing.push_back(kind);
  RunConfig cfg = load_config_text(run_schema(), imp.toml_without(missing), config_path.string(), {}, reg);
  cfg.path = config_path;
  const toml::table t = toml::parse(imp.toml);
  for (const auto& kind : missing) {
    PluginChoice c{kind, t[kind]["model"].value<std::string>().value_or(""), {}};
    for (const auto& [k, v] : *t[kind].as_table())
      if (k.str() != "model") c.params.set(std::string(k.str()), v.value<double>().value_or(0.0));
    cfg.plugins[kind] = c;
  }
  return cfg;
}

// What a line of a CML file is: 0 blank, 1 section header, 2 numbers, 3 text (labels).
inline std::vector<int> line_kinds(const std::string& text) {
  std::vector<int> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    std::istringstream words(l);
    std::string w;
    if (!(words >> w)) out.push_back(0);
    else if (w[0] == '*') out.push_back(1);
    else {
      char* end = nullptr;
      std::strtod(w.c_str(), &end);
      out.push_back(*end == '\0' ? 2 : 3);
    }
  }
  return out;
}

}  // namespace hdisim::test
