// hdisim inspect friction MODEL --p LIST --vx LIST [--vy LIST] [--h H]: a friction
// plugin's traction law as a CSV table, one row per contact pressure and sliding velocity.
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/inspect/plugin_laws.hpp"

namespace hdisim::cli {

namespace {

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& model = args.positional(1);
  const auto p = number_list(args, "p", "0,1e5,1e6,1e7", /*allow_any_sign=*/true);
  for (double v : p)
    if (v < 0)
      throw std::invalid_argument("--p: contact pressures are >= 0 (the contact model's output), got " + value_text(v));
  // The slider at rest over a disk moving at 24 m/s along +x slides at -24 m/s.
  const auto vx = number_list(args, "vx", "-24,-1,0", /*allow_any_sign=*/true);
  auto vy = number_list(args, "vy", "0", /*allow_any_sign=*/true);
  if (vy.size() == 1) vy.assign(vx.size(), vy[0]);
  if (vy.size() != vx.size())
    throw UsageError("hdisim inspect: --vy takes one value or as many as --vx (" + std::to_string(vx.size()) +
                     "), got " + std::to_string(vy.size()));
  const auto h = number_list(args, "h", "0", /*allow_any_sign=*/true);
  if (h.size() != 1) throw UsageError("hdisim inspect: --h takes one spacing, got " + std::to_string(h.size()));
  PluginRegistry registry = make_registry(args);
  auto law = registry.create<FrictionLaw>(kind::friction, model,
                                          inspect_plugin_params(kind::friction, model, args, registry));

  print_friction_table(*law, model, p, vx, vy, h[0], out);
  return kExitOk;
}

}  // namespace

InspectKind inspect_friction() {
  return {"friction",
          "prints p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa as CSV: the traction on the slider for each contact pressure p "
          "and each sliding velocity (vx, vy) of the slider relative to the disk surface (a dissipative law "
          "opposes it), at the spacing --h.",
          {{"p", 0, "LIST", "friction: comma-separated contact pressures in Pa, >= 0 (default 0,1e5,1e6,1e7)"},
           {"vx", 0, "LIST", "friction: sliding velocities along x in m/s (default -24,-1,0: a disk at 24 m/s)"},
           {"vy", 0, "LIST", "friction: along y, one value or one per --vx (default 0)"},
           {"h", 0, "LIST", "friction: the local spacing in metres, one value (default 0)"}},
          run};
}

}  // namespace hdisim::cli
