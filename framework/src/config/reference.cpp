#include "hdisim/config/reference.hpp"

#include <charconv>
#include <sstream>

#include "hdisim/config/schema.hpp"
#include "hdisim/plugin/kinds.hpp"

namespace hdisim {

namespace {

std::string number_text(double d) {
  char buf[32];
  // Shortest text that reads back as the same double: defaults print as declared.
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void table(std::ostream& os, const ParamList& list) {
  if (list.specs().empty()) {
    os << "No parameters.\n\n";
    return;
  }
  os << "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
  for (const auto& s : list.specs()) {
    const std::string def = s.required() ? "required" : "`" + value_text(*s.default_value) + "`";
    const std::string range = s.range_text().empty() ? "any" : s.range_text();
    os << "| `" << s.name << "` | " << to_string(s.type) << " | " << cell(s.unit) << " | " << cell(def) << " | "
       << cell(range) << " | " << cell(s.doc) << " |\n";
  }
  os << "\n";
}

const char* kIntro = R"(# Configuration reference

<!-- Generated from the parameter declarations by `hdisim docs config`; do not edit.
     Regenerate with: build/bin/hdisim docs config > docs/configuration.md
     (tests/cli checks that this file matches the declarations). -->

One TOML file describes a run. Every key carries its SI unit in its name
(`fh_m`, `pressure_Pa`). The checker (`hdisim check CONFIG`, and every command that
reads a config) refuses unknown sections and keys, values of the wrong type or out
of range, and unknown plugin names; each error names the file, line and column, the
key, what was expected and the valid choices, with a did-you-mean for near misses:

```
run.toml:12:1: error: [slip] unknown key 'cutof_m'; did you mean 'cutoff_m'? valid keys: blend_m, cutoff_m, model
```

Any value can be overridden from the command line with `--set SECTION.KEY=VALUE`
(repeatable, applied before validation), a parameter of one model of a plugin section
with `--set KIND.MODEL.KEY=VALUE` (`--set slip.fk_wu_bogy.cutoff_m=0.2e-9`). VALUE is
TOML (`1e-9`, `true`, `[1, 2]`, `"text"`); a bare word is a string (`--set
slip.model=first_order`). An error in an override names the override instead of a
line. `-o DIR` is `--set output.dir=DIR`.

Relative paths in a config (`[slider] abs`, `[plugins] search_path`) are read from
the config file's folder.

## Framework sections

Every framework section may be omitted; its defaults apply.

)";

const char* kPluginIntro = R"(## Plugin sections

A plugin section chooses the model of one kind of physics with `model = "name"`. The
parameters of a model go in a sub-table named after it, so that one config holds the
parameters of several models and `--set KIND.model=NAME` swaps between them:

```toml
[contact]
model = "influence_coefficient"
[contact.influence_coefficient]
offset_m = 1.2e-9
[contact.greenwood_williamson]        # used with --set contact.model=greenwood_williamson
asperity_mean_height_m = 0.5e-9
```

Every model's table is checked against that plugin's own declaration. Problems in
the tables of the models not in use are warnings (on stderr, with their line): they
do not stop the run, and they become errors when that model is chosen.

The flat form, parameters beside `model` (`[slip] model = "fk_wu_bogy"`, `cutoff_m =
0.3e-9`), is still read: they are the parameters of the model the file names (when
it names none, of the model in use), so `--set slip.model=first_order` leaves them to
`fk_wu_bogy`. A flat key given by `--set KIND.KEY=VALUE` is the model in use's. A key
given both flat and in the same model's table is an error, unless one of the two is
an override, which wins.

A kind with a default model uses it when the section is absent (or holds only models'
tables); the others are off unless chosen (`model = "none"` also turns them off). The
models below are the built-in plugins; plugins from `[plugins] search_path`,
`$HDISIM_PLUGIN_PATH` or `--plugin-path` are listed by `hdisim plugins`.

)";

const char* kPluginsSectionDoc = R"(## [plugins]

| key | type | unit | default | allowed | description |
|---|---|---|---|---|---|
| `search_path` | array of strings | 1 | `[]` | any | Folders with extra plugin libraries (`*.so`), relative to the config file; loaded before any plugin section is checked. |

Plugins are also loaded from the built-in folder (`lib/hdisim/plugins` next to the
`hdisim` executable), the colon-separated folders of `$HDISIM_PLUGIN_PATH`, and each
`--plugin-path DIR`, in that order. A (kind, name) defined by two libraries is an error.
)";

}  // namespace

std::string value_text(const ParamValue& v) {
  struct Visitor {
    std::string operator()(double d) const { return number_text(d); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& a) const {
      std::string out = "[";
      for (std::size_t i = 0; i < a.size(); ++i) out += (i ? ", " : "") + number_text(a[i]);
      return out + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

std::string param_summary(const ParamSpec& s) {
  std::string out = s.name + " (" + to_string(s.type) + (s.unit != "1" ? ", " + s.unit : "") + ") ";
  out += s.required() ? "required" : "default " + value_text(*s.default_value);
  if (auto r = s.range_text(); !r.empty()) out += ", " + r;
  return out + ": " + s.doc;
}

std::string configuration_reference(const ConfigSchema& schema, const PluginRegistry& registry) {
  std::ostringstream os;
  os << kIntro;
  for (const auto& s : schema.sections) {
    os << "### [" << s.name << "]\n\n" << s.doc << "\n\n";
    table(os, s.params());
  }
  os << kPluginIntro;
  for (const auto& s : plugin_sections()) {
    const PluginKind& k = *find_plugin_kind(s.kind);
    os << "### [" << s.kind << "]\n\n" << s.doc << " `model` names a " << k.noun << " ("
       << (s.default_model ? "default `\"" + *s.default_model + "\"`" : std::string("default: off")) << ").\n\n";
    const auto names = registry.names(s.kind);
    if (names.empty()) os << "No built-in " << k.noun << "s.\n\n";
    for (const auto& name : names) {
      const PluginRecord& r = *registry.find(s.kind, name);
      os << "#### model = \"" << r.name << "\"\n\n" << r.description << " (version " << r.version << ")";
      if (!r.params.specs().empty()) os << "; parameters in `[" << s.kind << "." << r.name << "]` (or beside `model`)";
      os << "\n\n";
      table(os, r.params);
    }
  }
  os << kPluginsSectionDoc;
  return os.str();
}

}  // namespace hdisim
