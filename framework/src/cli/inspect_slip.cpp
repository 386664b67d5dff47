// hdisim inspect slip MODEL --D LIST: a slip plugin's flow factor as a CSV table.
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_laws.hpp"

namespace hdisim::cli {

namespace {

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& model = args.positional(1);
  const auto d = number_list(args, "D", "0.01,0.1,1,10,100");
  PluginRegistry registry = make_registry(args);
  auto slip = registry.create<SlipModel>(kind::slip, model, inspect_plugin_params(kind::slip, model, args, registry));

  print_slip_table(*slip, model, d, out);
  return kExitOk;
}

}  // namespace

InspectKind inspect_slip() {
  return {"slip",
          "prints D,Qp,Qbar as CSV for each inverse Knudsen number D. Models that switch law by spacing get "
          "the spacing at ambient pressure, h = 2 D lambda / sqrt(pi) with lambda = 63.5e-9 m (the default "
          "[air] mean_free_path_m).",
          {{"D", 0, "LIST", "slip: comma-separated inverse Knudsen numbers (default 0.01,0.1,1,10,100)"}},
          run};
}

}  // namespace hdisim::cli
