// hdisim inspect friction MODEL --p LIST --vx LIST [--vy LIST] [--h H]: a friction
// plugin's traction law as a CSV table, one row per contact pressure and sliding velocity.
#include <cmath>

#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/config/reference.hpp"
#include "hdisim/friction_law.hpp"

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

  // Every pressure with every velocity, in one field-wise call as the solver makes it.
  std::vector<double> pc, sx, sy;
  for (double pk : p)
    for (std::size_t k = 0; k < vx.size(); ++k) {
      pc.push_back(pk);
      sx.push_back(vx[k]);
      sy.push_back(vy[k]);
    }
  const std::vector<double> spacing(pc.size(), h[0]);
  std::vector<double> tx(pc.size()), ty(pc.size());
  law->traction({pc, sx, sy, spacing}, tx, ty);
  for (std::size_t k = 0; k < pc.size(); ++k)
    if (!std::isfinite(tx[k]) || !std::isfinite(ty[k]))
      throw std::invalid_argument("friction law '" + model + "' gives a non-finite traction at p = " +
                                  value_text(pc[k]) + " Pa, v = (" + value_text(sx[k]) + ", " + value_text(sy[k]) +
                                  ") m/s");
  out << "p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa\n";
  // + 0.0: no traction prints as 0, not as the -0 of a law's -mu p v / |v| at v = 0.
  for (std::size_t k = 0; k < pc.size(); ++k)
    out << value_text(pc[k]) << "," << value_text(sx[k]) << "," << value_text(sy[k]) << ","
        << value_text(tx[k] + 0.0) << "," << value_text(ty[k] + 0.0) << "\n";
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
