// hdisim inspect contact MODEL --surface FILE (--load-N F | --approach-m D): a contact
// plugin pressing two surfaces together, as one JSON object on stdout; with -o DIR
// also contact.json, contact_fields.csv and contact_pressure.png.
#include "hdisim/cli/inspect.hpp"
#include "hdisim/cli/run_options.hpp"
#include "hdisim/inspect/plugin_laws.hpp"

namespace hdisim::cli {

namespace {

int run(const ParsedArgs& args, std::ostream& out) {
  const std::string& model = args.positional(1);
  const auto surface_file = args.value("surface");
  if (!surface_file) throw UsageError("hdisim inspect contact: --surface FILE is required (CSV x_m,y_m,gap_m)");
  const bool by_load = args.value("load-N").has_value(), by_approach = args.value("approach-m").has_value();
  if (by_load == by_approach)
    throw UsageError("hdisim inspect contact: give exactly one of --load-N F (force control) and --approach-m D "
                     "(displacement control)");
  const std::string option = by_load ? "load-N" : "approach-m";
  const auto values = number_list(args, option, "1", !by_load);
  if (values.size() != 1) throw UsageError("hdisim inspect contact: --" + option + " takes one number");
  const double target = values[0];

  PluginRegistry registry = make_registry(args);
  auto contact =
      registry.create<ContactModel>(kind::contact, model, inspect_plugin_params(kind::contact, model, args, registry));
  out << inspect_contact_probe(*contact, model, *surface_file, by_load, target, args.value("output")).dump() << "\n";
  return kExitOk;
}

}  // namespace

InspectKind inspect_contact() {
  return {"contact",
          "presses two surfaces together: --surface FILE is a CSV x_m,y_m,gap_m on a uniform grid (the "
          "separation of the undeformed surfaces at zero approach, each node the centre of a dx*dy cell); "
          "--approach-m D moves them together by D (gap - D), --load-N F finds the approach that carries F. "
          "Prints one JSON object (force_N, approach_m, contact_area_m2, max_pressure_Pa, iterations, "
          "converged, ...); -o DIR also writes contact.json, contact_fields.csv (x_m,y_m,p_Pa,gap_m,"
          "deformation_m, gap_m after approach and deformation) and contact_pressure.png.",
          {{"surface", 0, "FILE", "contact: surface CSV with columns x_m,y_m,gap_m"},
           {"load-N", 0, "F", "contact: force control, the load to carry (N, > 0)"},
           {"approach-m", 0, "D", "contact: displacement control, the approach (m, any sign)"},
           {"output", 'o', "DIR", "contact: also write contact.json, contact_fields.csv and contact_pressure.png"}},
          run};
}

}  // namespace hdisim::cli
