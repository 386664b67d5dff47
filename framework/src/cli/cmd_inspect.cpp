// hdisim inspect KIND MODEL: dispatch to the kinds of framework/src/cli/inspect_*.cpp.
#include <charconv>
#include <cmath>

#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_list.hpp"
#include "hdisim/plugin/suggest.hpp"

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

RunConfig inspect_config(const std::string& kind, const std::string& model, const ParsedArgs& args,
                         PluginRegistry& registry) {
  return plugin_config(kind, model, args.values("set"), registry);
}

Params inspect_plugin_params(const std::string& kind, const std::string& model, const ParsedArgs& args,
                             PluginRegistry& registry) {
  return inspect_config(kind, model, args, registry).plugin(kind)->params;
}

std::vector<double> number_list(const ParsedArgs& args, const std::string& name, const std::string& fallback,
                                bool allow_any_sign) {
  const std::string text = args.value(name).value_or(fallback);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    double d = 0;
    auto r = std::from_chars(item.data(), item.data() + item.size(), d);
    if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size())
      throw UsageError("hdisim inspect: --" + name + ": '" + item + "' is not a number (expected e.g. --" + name +
                       " " + fallback + ")");
    if (!std::isfinite(d) || (!allow_any_sign && !(d > 0)))
      throw std::invalid_argument("--" + name + ": every value must be a finite number" +
                                  (allow_any_sign ? "" : " > 0") + ", got " + item);
    out.push_back(d);
    start = comma + 1;
  }
  return out;
}

Command inspect_command() { return {spec, run}; }

}  // namespace hdisim::cli
