// hdisim inspect adhesion MODEL --h LIST: an adhesion plugin's pressure law as a CSV table.
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_laws.hpp"

namespace hdisim::cli {

namespace {

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& model = args.positional(1);
  const auto h = number_list(args, "h", "0.2e-9,0.3e-9,0.5e-9,1e-9,2e-9,5e-9", /*allow_any_sign=*/true);
  PluginRegistry registry = make_registry(args);
  auto adhesion = registry.create<AdhesionModel>(kind::adhesion, model,
                                                 inspect_plugin_params(kind::adhesion, model, args, registry));
  print_adhesion_table(*adhesion, h, out);
  return kExitOk;
}

}  // namespace

InspectKind inspect_adhesion() {
  return {"adhesion",
          "prints h_m,p_Pa as CSV: the pressure on the slider (negative pulls it toward the disk) at each local "
          "spacing h of the mean surfaces, zero and negative (contact) included.",
          {{"h", 0, "LIST",
            "adhesion: comma-separated spacings in metres, any sign (default 0.2e-9,...,5e-9); friction: one "
            "spacing (default 0)"}},
          run};
}

}  // namespace hdisim::cli
