// hdisim plugins: every loaded plugin with its metadata and declared parameters,
// straight from the libraries (nothing here is typed in twice).
#include "hdisim/cli/cli.hpp"
#include "hdisim/cli/command.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_list.hpp"
#include "hdisim/plugin/kinds.hpp"
#include "hdisim/plugin/suggest.hpp"

namespace hdisim::cli {

namespace {

CommandSpec spec() {
  CommandSpec s{"plugins", "List every loaded plugin with its kind, version, library and parameters.",
                "Plugins come from the built-in folder, $HDISIM_PLUGIN_PATH (colon-separated) and each\n"
                "--plugin-path, in that order. Each parameter line reads\n"
                "  name (type, unit) default VALUE, RANGE: description"};
  s.options.push_back({"kind", 0, "KIND", "list only plugins of this kind (slip, suspension, contact, ...)"});
  add_plugin_path_option(s);
  return s;
}

int run(const ParsedArgs& args, std::ostream& out) {
  const auto kind = args.value("kind");
  if (kind && !find_plugin_kind(*kind))
    throw UsageError("hdisim plugins: unknown kind '" + *kind + "'" + did_you_mean_then(*kind, plugin_kind_names(), "kinds: " + join(plugin_kind_names())));
  print_plugins(make_registry(args), kind, out);
  return kExitOk;
}

}  // namespace

Command plugins_command() { return {spec, run}; }

}  // namespace hdisim::cli
