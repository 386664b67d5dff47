// hdisim inspect KIND MODEL: dispatch to the kinds of framework/src/cli/inspect_*.cpp.
#include <cmath>

#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_list.hpp"
#include "hdisim/plugin/suggest.hpp"
#include "hdisim/text.hpp"

#define HDISIM_INSPECT_KINDS(X) \
  X(slip)                       \
  X(adhesion)                   \
  X(contact)                    \
  X(friction)                   \
  X(disk_profile)

namespace hdisim::cli {

#define HDISIM_INSPECT_DECLARE(k) InspectKind inspect_##k();
HDISIM_INSPECT_KINDS(HDISIM_INSPECT_DECLARE)
#undef HDISIM_INSPECT_DECLARE

namespace {

const std::vector<InspectKind>& kinds() {
#define HDISIM_INSPECT_ENTRY(k) inspect_##k(),
  static const std::vector<InspectKind> table = {HDISIM_INSPECT_KINDS(HDISIM_INSPECT_ENTRY)};
#undef HDISIM_INSPECT_ENTRY
  return table;
}

std::vector<std::string> kind_names() {
  std::vector<std::string> names;
  for (const auto& k : kinds()) names.emplace_back(k.kind);
  return names;
}

CommandSpec spec() {
  std::string description;
  for (const auto& k : kinds()) description += std::string("inspect ") + k.kind + " MODEL: " + k.summary + "\n";
  description += "--set KEY=VALUE sets the plugin's parameters (see `hdisim plugins`).";
  CommandSpec s{"inspect", "Evaluate one plugin's law on its own (kinds: " + join(kind_names()) + ").", description};
  s.positionals = {{"KIND", "plugin kind; supported: " + join(kind_names()), true}, {"MODEL", "plugin name", true}};
  for (const auto& k : kinds())
    for (const auto& o : k.options) {
      bool seen = false;
      for (const auto& e : s.options) seen = seen || e.name == o.name;
      if (!seen) s.options.push_back(o);
    }
  add_set_option(s, "KEY=VALUE", "plugin parameter, VALUE in TOML syntax");
  add_plugin_path_option(s);
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& kind = args.positional(0);
  for (const auto& k : kinds())
    if (kind == k.kind) return k.run(args, out);
  const auto valid = kind_names();
  throw UsageError("hdisim inspect: unknown kind '" + kind + "'" +
                   did_you_mean_then(kind, valid, "supported: " + join(valid)));
}

}  // namespace

Params inspect_plugin_params(const std::string& kind, const std::string& model, const ParsedArgs& args,
                             PluginRegistry& registry) {
  return plugin_config(kind, model, args.values("set"), registry).plugin(kind)->params;
}

std::vector<double> number_list(const ParsedArgs& args, const std::string& name, const std::string& fallback,
                                bool allow_any_sign) {
  std::vector<double> out;
  for (const std::string& item : text::split(args.value(name).value_or(fallback))) {
    double d = 0;
    if (!text::parse_number(item, d))
      throw UsageError("hdisim inspect: --" + name + ": '" + item + "' is not a number (expected e.g. --" + name +
                       " " + fallback + ")");
    if (!std::isfinite(d) || (!allow_any_sign && !(d > 0)))
      throw std::invalid_argument("--" + name + ": every value must be a finite number" +
                                  (allow_any_sign ? "" : " > 0") + ", got " + item);
    out.push_back(d);
  }
  return out;
}

Command inspect_command() { return {spec, run}; }

}  // namespace hdisim::cli
